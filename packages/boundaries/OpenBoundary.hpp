#pragma once
// An open boundary: a plane across a channel where water comes in (or goes
// out) with a prescribed surface elevation eta(t) and depth-uniform velocity
// u(t) (InflowSeries), through a buffer of `layers` particle layers behind
// the plane (doc/theory.md, section 15).
//
// With xi = side (x_axis - position) the distance into the fluid, the buffer
// is -L <= xi < 0, L = layers dx. Its particles are boundary particles
// (ParticleKind::Dummy) that carry the prescribed motion: each one sits at
// x_axis = rest + X(t), X = int u dt, with velocity u along the axis and
// w = (z - z_b) / (d + eta) d eta/dt upwards, and the acceleration of that
// motion, so that both schemes' wall treatment applies unchanged: the fluid
// sees the buffer's velocity in its viscous term and divergence, and the
// Adami wall pressure extrapolates the fluid's pressure into the buffer with
// (g - a_b): a Neumann condition, dp/dn = rho (g - a_b).n, not a free surface.
//
// After each step:
//   - a buffer particle that crossed the plane (xi >= 0) becomes fluid;
//   - a fluid particle that crossed it the other way (water going out)
//     joins the buffer and moves with it from there;
//   - buffer particles above the prescribed surface (z > z_0 + eta + dx/2)
//     are discarded at once, those behind the buffer (xi < -L - dx/2, out
//     of the fluid's reach) at the next rebuild;
//   - the buffer lattice is kept full: layer q sits at rest = position -
//     side (q + 1/2) dx, level j at z_j = z_b + (j + 1/2) dx, lateral column
//     k (3D) at y_k; a layer is created when it enters the buffer
//     (xi >= -L) and filled with every level below the surface (z_j < z_0 +
//     eta), and a level is added to the layers present when the surface
//     rises above it.
// The lattice bookkeeping is the same on every rank (it depends on t only);
// each rank creates the new particles in the cells it owns, with IDs counted
// in a fixed order from a shared next ID, so that the run is the same on any
// number of ranks.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "boundaries/InflowSeries.hpp"
#include "core/Dimension.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"

namespace nami {

namespace fields {
// fields::openBoundary, the buffer label, is declared with the shared names
// (core/ParticleSet.hpp): the wall contact reads it.
/// The buffer particle's coordinate along the boundary's axis at X = 0.
inline const std::string openBoundaryRest = "open boundary rest";
}  // namespace fields

template <int Dim>
struct OpenBoundarySettings {
  std::string path;  ///< the parameter path, for messages (e.g. "Nami/Boundaries/Inflow")
  int label = 1;     ///< the value of the "open boundary" field of its buffer
  int axis = 0;      ///< the horizontal axis normal to the plane
  double position = 0.0;
  int side = 1;               ///< +1: the fluid lies above position, the buffer below; -1: the opposite
  int layers = 4;             ///< buffer thickness in particle spacings
  double bed = 0.0;           ///< z_b, the bed elevation under the buffer (m)
  double level = 0.0;         ///< z_0, the still-water level (m); d = z_0 - z_b
  double lateralLower = 0.0;  ///< 3D: the buffer's extent along the other horizontal axis (m)
  double lateralUpper = 0.0;
  double spacing = 0.0;  ///< dx
  double referenceDensity = 1000.0;
  double gravity = 9.81;
  std::shared_ptr<const InflowSeries> series;

  double depth() const { return level - bed; }
  double thickness() const { return layers * spacing; }
};

/// What one update asks of the particle set: the caller appends `createIds`
/// at `create` (then initialize()), and rebuilds with `discard`.
template <int Dim>
struct OpenBoundaryChanges {
  std::vector<int> becameFluid;   ///< owned indices that turned fluid
  std::vector<GlobalId> discard;  ///< owned IDs to drop now (above the surface)
  /// Owned IDs to drop at the next rebuild (behind the buffer, out of the
  /// fluid's reach): they move on with it, marked -label, until then.
  std::vector<GlobalId> discardLater;
  std::vector<GlobalId> createIds;  ///< the new buffer particles this rank owns
  std::vector<Point<Dim>> create;
  bool created = false;  ///< whether any rank creates a particle (the same on every rank)
  bool rebuild = false;  ///< whether any rank creates or drops now (the same on every rank)
  bool any = false;      ///< whether any rank changed anything (the same on every rank)
};

/// Global counts of one open boundary since the run began.
struct OpenBoundaryCounters {
  GlobalId created = 0;         ///< buffer particles created
  GlobalId handedToFluid = 0;   ///< buffer particles that became fluid
  GlobalId takenFromFluid = 0;  ///< fluid particles that joined the buffer (even if discarded at once)
  GlobalId discarded = 0;       ///< buffer particles discarded (behind the buffer, above the surface)
  GlobalId sceneFluid = 0;      ///< fluid of the scene in the buffer zone, replaced at set-up
};

template <int Dim>
class OpenBoundary {
 public:
  using Owns = std::function<bool(const Point<Dim>&)>;

  explicit OpenBoundary(OpenBoundarySettings<Dim> settings);

  /// Adds the fields the buffer needs and writes (a no-op for those that exist).
  static void addFields(ParticleSet<Dim>& particles);

  /// Collective, a fresh run at time t: the scene's fluid in the buffer zone
  /// is discarded and the buffer lattice below the surface at t planned.
  OpenBoundaryChanges<Dim> start(const ParticleSet<Dim>& particles, double t, GlobalId& nextId, const Owns& owns);

  /// Collective, after a step that ended at t (see the header comment).
  OpenBoundaryChanges<Dim> update(ParticleSet<Dim>& particles, double t, GlobalId& nextId, const Owns& owns);

  /// The fields of the particles appended for `changes`, from local index first.
  void initialize(ParticleSet<Dim>& particles, int first, const OpenBoundaryChanges<Dim>& changes, double t) const;

  /// The buffer's velocity over a step from t0 to t1 (the displacement's
  /// over the step) and its acceleration at the step's middle.
  void setStepKinematics(ParticleSet<Dim>& particles, double t0, double t1) const;
  /// The buffer's velocity and acceleration at time t (before the first step).
  void setKinematics(ParticleSet<Dim>& particles, double t) const;

  /// The global number of buffer particles (collective).
  GlobalId bufferParticles(const ParticleSet<Dim>& particles) const;

  const OpenBoundarySettings<Dim>& settings() const { return settings_; }
  const OpenBoundaryCounters& counters() const { return counters_; }

  /// The state a checkpoint keeps (lattice bookkeeping and counters), keyed
  /// by name; restore() takes it back.
  std::map<std::string, double> checkpointScalars() const;
  void restore(const std::map<std::string, double>& scalars);

 private:
  double xiOf(double axisCoordinate) const { return settings_.side * (axisCoordinate - settings_.position); }
  double layerRest(long q) const { return settings_.position - settings_.side * (q + 0.5) * settings_.spacing; }
  double levelHeight(long j) const { return settings_.bed + (j + 0.5) * settings_.spacing; }
  int lateralColumns() const;
  double lateralCoordinate(int k) const;
  bool insideLateral(const ConstFieldView& x, int i) const;
  /// The first layer that has not crossed the plane at displacement X.
  long frontLayer(double X) const;
  /// Plans the slots of layers [q0, q1], levels [j0, j1), every lateral column.
  void planSlots(long q0, long q1, long j0, long j1, double X, GlobalId& nextId, const Owns& owns,
                 OpenBoundaryChanges<Dim>& out);
  /// Levels and layers after the surface and the buffer moved.
  void planLattice(double t, GlobalId& nextId, const Owns& owns, OpenBoundaryChanges<Dim>& out);
  /// Buffer velocity (along, rise * (z - z_b)) and acceleration (alongRate, riseRate * (z - z_b)).
  void setBufferMotion(ParticleSet<Dim>& particles, double along, double alongRate, double rise, double riseRate) const;

  OpenBoundarySettings<Dim> settings_;
  long backLayer_ = -1;  ///< the last lattice layer created and still present
  long levels_ = 0;      ///< lattice levels 0 .. levels_ - 1 filled
  OpenBoundaryCounters counters_;
};

/// Collective: carries out one round of changes of the given boundaries
/// (changes[b] from boundaries[b]): appends and initializes the new
/// particles and rebuilds the domain, dropping the discarded ones, or, when
/// particles only changed roles, refreshes their ghosts. A scheme's
/// becameFluid() must see the indices before this.
template <int Dim>
void applyOpenBoundaryChanges(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain,
                              const std::vector<std::unique_ptr<OpenBoundary<Dim>>>& boundaries,
                              const std::vector<OpenBoundaryChanges<Dim>>& changes, double t);

}  // namespace nami
