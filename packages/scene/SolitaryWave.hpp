#pragma once
// A solitary wave as the initial state of a tsunami run: the first-order
// (Boussinesq) solitary wave of Titov & Synolakis (1995, J. Waterw. Port
// Coast. Ocean Eng. 121(6), 308-316, eqs. 6-7), as the NTHMP benchmarks start
// it, on still water of depth d over a flat bed, travelling along axis 0:
//
//   eta(x) = H sech^2(gamma (x - x_s) / d),  gamma = sqrt(3 H / (4 d))
//   u(x)   = s eta(x) sqrt(g / d)   (s = +1 or -1, the Direction; uniform over the depth)
//   c      = sqrt(g (d + H))        (its celerity)
//
// eta is measured from the still-water level; the Tank and Terrain scenes
// fill every lattice node below (still level + eta(x)) with fluid, and the
// hydrostatic initial pressure is taken below that raised surface. Over
// terrain, d is the depth the wave is set up for (the NTHMP benchmarks' flat
// offshore depth); the wave should start where the bed is flat at that depth.
#include <optional>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "scene/LatticeBox.hpp"

namespace nami {

struct SolitaryWave {
  double height = 0.0;      ///< H (m)
  double depth = 1.0;       ///< d, the still depth where the wave starts (m)
  double crest = 0.0;       ///< x_s, the crest's position on axis 0 (m)
  double direction = 1.0;   ///< +1: travels towards +x; -1: towards -x
  double stillLevel = 0.0;  ///< the still-water surface's height on the vertical axis (m)

  double gamma() const;
  /// eta(x) above the still-water level (m).
  double elevation(double x) const;
  /// The raised surface's height, stillLevel + eta(x) (m).
  double surface(double x) const { return stillLevel + elevation(x); }
  /// The horizontal velocity along axis 0 at (x, z): the first-order form is
  /// uniform over the depth, so z does not enter (m/s).
  double velocity(double x, double z, double gravity) const;
  double celerity(double gravity) const;
};

/// The water column [lower, upper] raised to the wave's surface: the nodes of
/// the column's lattice (LatticeBox) in each lattice column along axis 0 that
/// lie below surface(x) of that column's centre, as one box per column, in
/// the order of x. Its still-water level is upper[Dim - 1]. The IDs follow
/// from the boxes alone, whatever the rank count.
template <int Dim>
void appendSolitaryWaveColumn(std::vector<LatticeBox<Dim>>& boxes, const SolitaryWave& wave, const Point<Dim>& lower,
                              const Point<Dim>& upper, double dx);

/// Sets velocity(x, z) along axis 0 (and 0 on the other axes) on the owned
/// fluid particles with IDs below latticeEnd (the scene's lattice).
template <int Dim>
void setSolitaryWaveVelocity(ParticleSet<Dim>& particles, const SolitaryWave& wave, double gravity,
                             GlobalId latticeEnd);

/// Declares the "Solitary Wave" sublist of the Scene.
void declareSolitaryWaveParameters(Teuchos::ParameterList& scene);

/// The wave of a validated "Scene" sublist, or none when Solitary Wave is not
/// Enabled. Throws InputError naming the parameter for a scene that cannot
/// hold one (Type other than Tank or Terrain). The still level is the caller's to set.
std::optional<SolitaryWave> solitaryWaveFromParameters(const Teuchos::ParameterList& sceneList);

}  // namespace nami
