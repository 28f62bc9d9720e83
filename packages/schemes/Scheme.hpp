#pragma once
// A scheme: what one time step computes and in which order, built from the
// shared operators (density, viscosity, PPE rows, pressure gradient, walls,
// shifting). Simulation owns what every scheme shares: the time-step rule,
// the blow-up check, probes, output and restart. A scheme is made by the
// factory it registers (SchemeRegistry.hpp) from a SchemeSetup.
//
//   scheme->initialize();              // a fresh run (or resume() after a restart)
//   while (...) scheme->advance(dt);   // t^n -> t^n + dt
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"

namespace Teuchos {
class ParameterList;
}

namespace nami {

/// What a scheme is built from. The particles hold position, kind, mass,
/// velocity, pressure and density; the scheme adds any other field it needs. `input` is the whole validated deck
/// (its Scheme sublist after the stability guard); it lives only while the
/// factory runs, so a scheme copies what it keeps.
template <int Dim>
struct SchemeSetup {
  ParticleSet<Dim>& particles;
  ParticleDomain<Dim>& domain;
  const Kernel<Dim>& kernel;
  const Teuchos::ParameterList& input;
  double referenceDensity = 1000.0;  ///< rho0 (Scene/Reference Density)
  Point<Dim> gravity{};              ///< Physics/Gravity
  double particleSpacing = 0.0;      ///< dx of the scene
  double referenceHeight = 0.0;      ///< H: Probes/Reference Height, else the initial fluid height
  bool freeSurface = true;           ///< false in a closed box (no free surface can form)
};

struct StepReport {
  bool rebuilt = false;   ///< the neighbour lists were rebuilt in this step
  int iterations = 0;     ///< solver iterations or sweeps of the step
  double residual = 0.0;  ///< relative residual an iterative solver reached; 0 when none is computed
};

/// Entries a scheme adds to summary.json (RunSummary's value types).
using SummaryEntries = std::vector<std::pair<std::string, std::variant<double, long, std::string>>>;
/// Scalars of a scheme's state beyond its particle fields, kept in a checkpoint.
using SchemeScalars = std::map<std::string, double>;

template <int Dim>
class Scheme {
 public:
  virtual ~Scheme() = default;
  /// The registered name (Scheme/Name), printed in the log and summary.
  virtual std::string name() const = 0;
  /// Before the first step of a fresh run, once velocity and pressure hold
  /// the initial condition (ghosts fresh).
  virtual void initialize() = 0;
  /// After a restart: the fields are the checkpoint's, `scalars` what
  /// checkpointScalars() returned when it was written.
  virtual void resume(const SchemeScalars& scalars) = 0;
  /// What a checkpoint must keep beyond the particle fields for a restart
  /// to continue as the run would have (to the bit for EISPH and WCSPH).
  virtual SchemeScalars checkpointScalars() const { return {}; }
  /// Advances the particles from t^n to t^n + dt. Collective.
  virtual StepReport advance(double dt) = 0;
  /// Owned particles (local indices) that have just turned from boundary
  /// into fluid, handed over by an open boundary: the scheme sets whatever
  /// state of its own they need from their fields as they are.
  virtual void becameFluid(const std::vector<int>& owned) { (void)owned; }
  /// A bound on dt of the scheme's own (e.g. an acoustic CFL), beside
  /// Simulation's advective, viscous and force rules; the same on every rank.
  virtual double timeStepLimit() const { return std::numeric_limits<double>::infinity(); }
  /// The largest eddy viscosity on this rank that the next step uses (0
  /// without a turbulence model): Simulation's viscous dt rule adds it to nu.
  virtual double largestEddyViscosity() const { return 0.0; }
  /// Bytes the scheme holds on this rank beyond the particle fields and the
  /// neighbour list (rows, matrix, solver vectors, stored pair geometry).
  virtual std::size_t bytes() const = 0;
  /// Collective: the scheme's own figures for summary.json.
  virtual SummaryEntries summary() const { return {}; }
};

}  // namespace nami
