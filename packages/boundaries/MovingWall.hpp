#pragma once
// A rigid moving wall: the wall and dummy particles that lay inside a box when
// the scene was built translate together along a unit direction e,
//
//   x_b(t) = x_b(0) + X(t) e,  u_b(t) = X'(t) e,  a_b(t) = X''(t) e,
//
// (over a step, the velocity that carries it from one position to the next)
// with X(t) from a WallMotion (a piston wave maker, a moving tank). The
// particles carry the motion in fields, so that it moves with them between
// ranks and into checkpoints: "moving wall" (1 on the moving particles),
// "position at rest" (x_b(0)) and fields::wallAcceleration. The velocity field
// holds u_b: the viscous term, the PPE's divergence and WCSPH's continuity
// equation see the wall's velocity through it; the Adami wall pressure takes
// (g - a_b) where a fixed wall takes g (doc/theory.md, moving walls).
#include <memory>
#include <string>
#include <utility>

#include "boundaries/WallMotion.hpp"
#include "core/Dimension.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

namespace fields {
inline const std::string movingWall = "moving wall";
inline const std::string restPosition = "position at rest";
}  // namespace fields

template <int Dim>
struct MovingWallSettings {
  Point<Dim> lower{};  ///< the box whose wall and dummy particles move (m)
  Point<Dim> upper{};
  Point<Dim> direction{};  ///< e, a unit vector
  std::shared_ptr<const WallMotion> motion;
};

template <int Dim>
class MovingWall {
 public:
  explicit MovingWall(MovingWallSettings<Dim> settings);

  /// At set-up: adds the fields and marks the owned wall and dummy particles
  /// inside the box. Collective; returns the global number marked.
  GlobalId mark(ParticleSet<Dim>& particles) const;

  /// Collective: the box, over all ranks, that the marked particles sweep over
  /// the motion's range; lower > upper on every axis when none is marked.
  std::pair<Point<Dim>, Point<Dim>> sweptBox(const ParticleSet<Dim>& particles) const;

  /// Sets velocity and wall acceleration of the owned marked particles to the
  /// motion's at time t; positions are left as they are.
  void setKinematics(ParticleSet<Dim>& particles, double t) const;

  /// For a step from t0 to t1: the velocity that carries the wall from its
  /// position at t0 to that at t1, (X(t1) - X(t0)) / (t1 - t0) e, so that fluid
  /// moved by the velocity the step gives it keeps its distance from the wall;
  /// the acceleration at the step's middle.
  void setStepKinematics(ParticleSet<Dim>& particles, double t0, double t1) const;

  /// Moves the owned marked particles to x_b(0) + X(t) e.
  void moveTo(ParticleSet<Dim>& particles, double t) const;

  const MovingWallSettings<Dim>& settings() const { return settings_; }

 private:
  MovingWallSettings<Dim> settings_;
};

}  // namespace nami
