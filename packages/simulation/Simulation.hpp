#pragma once
// One run of Nami, assembled from a validated input: the scene's particles,
// the kernel, the distributed domain and, when a scheme is chosen, the time
// loop with its probes and output. Only what the input uses is built.
//
//   Simulation<2> sim(comm, *input);          // or (comm, *input, "run/checkpoint.h5")
//   sim.run(std::cout);
#include <iosfwd>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include "boundaries/MovingWall.hpp"
#include "boundaries/OpenBoundary.hpp"
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "operators/SpongeLayer.hpp"
#include "scene/SolitaryWave.hpp"

namespace nami {

template <int Dim>
class Scheme;
template <int Dim>
class ProbeRecorder;
template <int Dim>
class SnapshotWriter;
class RunDiagnostics;
class RunSummary;
template <int Dim>
class InundationMaps;

struct RunTotals {
  long steps = 0;
  double simulatedTime = 0.0;
  double wallSeconds = 0.0;
  double particleSteps = 0.0;
  long solverIterations = 0;
  int maxSolverIterations = 0;
  bool iterativeSolver = false;  ///< some step reported a residual (an iterative solve)
};

template <int Dim>
class Simulation {
 public:
  /// Checks the input (preflight, the memory estimate), then builds the
  /// scene, or restores it from a checkpoint written by an earlier run of the
  /// same deck (any rank count). Collective; throws the same InputError on
  /// every rank for bad input, an unusable output directory, a run that
  /// would not fit in memory, and a checkpoint that cannot be read or was
  /// written by another deck.
  Simulation(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const Teuchos::ParameterList& input,
             const std::string& restartFile = "");
  ~Simulation();

  /// Runs to the end time and reports on `log` (rank 0 writes). Throws
  /// BlowUpError, after writing a final snapshot, when the run blows up.
  void run(std::ostream& log);

  ParticleSet<Dim>& particles() { return *particles_; }
  ParticleDomain<Dim>& domain() { return *domain_; }
  const Kernel<Dim>& kernel() const { return kernel_; }
  double time() const { return time_; }
  long step() const { return step_; }
  const RunTotals& totals() const { return totals_; }
  /// The scheme that steps the run, or null for Scheme/Name = None.
  Scheme<Dim>* scheme() { return scheme_.get(); }
  /// Fluid particles deleted beyond the outflow plane in the last step (the
  /// total, those of the set-up's first rebuild included: domain().counters().deleted).
  GlobalId deletedInLastStep() const { return deletedInLastStep_; }

 private:
  /// Marks the moving wall's particles (or finds them in the checkpoint) and
  /// checks that they stay inside the domain; throws InputError otherwise.
  void setUpMovingWall(const MovingWallSettings<Dim>& wall, const DomainSettings<Dim>& domain);
  /// Builds the open boundaries; a fresh run fills their buffers, a restart
  /// takes their state from the checkpoint's scalars. Collective.
  void setUpOpenBoundaries(const std::vector<OpenBoundarySettings<Dim>>& settings,
                           const std::map<std::string, double>& scalars);
  /// After a step that ended at t: each open boundary's update, then the
  /// particles it asks for appended and the domain rebuilt. Collective.
  void updateOpenBoundaries(double t);
  void applyOpenBoundaryChanges(std::vector<OpenBoundaryChanges<Dim>>& changes, double t);
  void reportParticleBlock(std::ostream& log);
  void timeLoop(std::ostream& log);
  void writeCheckpoint();
  void writeMaps();
  /// Collective: the figures of the summary; status "completed" or "blow-up".
  RunSummary summarize(const std::string& status, const std::string& message) const;
  /// Collective: writes <output>/summary.json, and prints the summary on `log` when given.
  void reportSummary(const RunSummary& summary, std::ostream* log);
  double fluidHeight() const;
  double maxFluidSpeed() const;
  void setHydrostaticPressure(double gravity);

  Teuchos::ParameterList input_;
  Kernel<Dim> kernel_;
  std::unique_ptr<ParticleSet<Dim>> particles_;
  std::unique_ptr<ParticleDomain<Dim>> domain_;
  std::unique_ptr<Scheme<Dim>> scheme_;
  std::unique_ptr<ProbeRecorder<Dim>> probes_;
  std::unique_ptr<SnapshotWriter<Dim>> snapshots_;
  std::unique_ptr<RunDiagnostics> diagnostics_;
  std::unique_ptr<InundationMaps<Dim>> maps_;  ///< Output/Inundation Maps, when asked for
  bool mapsResumed_ = false;
  std::string outputDirectory_;
  /// Lattice particles hold the IDs below this, the Extra Fluid Particles
  /// the rest; they do not count for the hydrostatic top and the fluid height.
  GlobalId latticeEnd_ = std::numeric_limits<GlobalId>::max();
  double referenceHeight_ = 0.0;
  double referenceVelocity_ = 0.0;
  double time_ = 0.0;
  long step_ = 0;
  double nextSnapshot_ = 0.0;
  bool restarted_ = false;
  double setupSeconds_ = 0.0;
  /// This rank's peak RSS when the constructor began: libraries, MPI, the input.
  double startupPeakBytes_ = 0.0;
  double setupPeakBytes_ = 0.0;  ///< peak resident bytes when the set-up ended
  RunTotals totals_;
  std::optional<SolitaryWave> solitaryWave_;     ///< Scene/Solitary Wave: initial surface and velocity
  std::optional<SpongeZone> sponge_;             ///< Boundaries/Sponge, applied after each step
  std::unique_ptr<MovingWall<Dim>> movingWall_;  ///< Boundaries/Moving Wall, moved around each step
  GlobalId movingWallParticles_ = 0;
  std::vector<std::unique_ptr<OpenBoundary<Dim>>> openBoundaries_;  ///< Boundaries/Inflow and Open Outlet
  GlobalId nextParticleId_ = 0;  ///< the ID the next particle an open boundary creates gets
  GlobalId deletedInLastStep_ = 0;
  std::vector<std::string> guardNotes_;  ///< the guard's changes and warnings, logged at the start
  /// Fluid particles at the start of run() and the removed count then: the
  /// fluid lost fraction is the particles removed since over the first.
  long fluidAtStart_ = 0;
  GlobalId removedAtStart_ = 0;
  double lostFluidFraction() const
  {
    return fluidAtStart_ > 0
               ? static_cast<double>(domain_->counters().removed - removedAtStart_) / static_cast<double>(fluidAtStart_)
               : 0.0;
  }
  std::vector<std::string> sceneNotes_;  ///< where the scene moved a deck corner onto its lattice, logged at the start
};

}  // namespace nami
