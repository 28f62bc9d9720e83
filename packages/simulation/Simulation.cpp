#include "simulation/Simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <system_error>
#include <variant>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_TimeMonitor.hpp>

#include "core/AgreedError.hpp"
#include "core/KernelParameters.hpp"
#include "core/PeakMemory.hpp"
#include "core/ScratchArray.hpp"
#include "input/InputValidation.hpp"
#include "input/ValueText.hpp"
#include "inundation/InundationMaps.hpp"
#include "io/Checkpoint.hpp"
#include "io/SnapshotWriter.hpp"
#include "operators/SpongeLayer.hpp"
#include "operators/SummationDensity.hpp"
#include "scene/InitialFlow.hpp"
#include "scene/SceneParameters.hpp"
#include "scene/TerrainParameters.hpp"
#include "schemes/SchemeParameters.hpp"
#include "schemes/SchemeRegistry.hpp"
#include "simulation/BlowUpCheck.hpp"
#include "simulation/OutputDirectory.hpp"
#include "simulation/ParticleStatistics.hpp"
#include "simulation/ProbeRecorder.hpp"
#include "simulation/RestartProvenance.hpp"
#include "simulation/RunDiagnostics.hpp"
#include "simulation/RunPreflight.hpp"
#include "simulation/RunSummary.hpp"
#include "simulation/StabilityGuard.hpp"
#include "simulation/TimeStepControl.hpp"

namespace nami {

namespace {
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

template <int Dim>
Point<Dim> gravityOf(const Teuchos::ParameterList& input)
{
  const auto g = input.sublist("Physics").get<Teuchos::Array<double>>("Gravity");
  Point<Dim> p;
  for (int a = 0; a < Dim; ++a) p[a] = g[a];
  return p;
}

template <std::size_t N>
double length(const std::array<double, N>& p)
{
  double s = 0.0;
  for (double v : p) s += v * v;
  return std::sqrt(s);
}

constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);
const char* checkpointFile = "checkpoint.h5";
const std::string schemeScalarPrefix = "scheme: ";
}  // namespace

template <int Dim>
Simulation<Dim>::Simulation(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const Teuchos::ParameterList& input,
                            const std::string& restartFile)
    : input_(input),
      kernel_(kernelFromParameters<Dim>(input.sublist("Kernel"), particleSpacing(input.sublist("Scene"))))
{
  const auto t0 = Clock::now();
  startupPeakBytes_ = static_cast<double>(peakResidentBytes());
  const Preflight<Dim> checked = preflight<Dim>(*comm, input_, kernel_);
  requireMemoryFits(checked.memory, checked.budget);
  const auto& settings = checked.domain;
  const bool closedBox = checked.closedBox;
  solitaryWave_ = checked.scene.solitaryWave;
  sceneNotes_ = checked.scene.notes;
  sponge_ = checked.sponge;
  const auto& sceneList = input_.sublist("Scene");
  const auto& schemeList = input_.sublist("Scheme");
  const InundationMapSettings mapSettings =
      inundationMapsFromParameters(input_.sublist("Output").sublist("Inundation Maps"), Dim);
  if (mapSettings.cell > 0.0 && schemeName(schemeList) != "None") {
    // The grid in the terrain's raster coordinates; other scenes' are their own.
    std::array<double, 2> offset{}, lower{}, upper{};
    if (checked.scene.terrain) {
      const TerrainSettings<Dim> terrain = terrainFromParameters<Dim>(sceneList.sublist("Terrain"));
      for (int a = 0; a + 1 < Dim; ++a) {
        offset[a] = terrain.offset[a];
        lower[a] = checked.scene.terrain->footprintLower()[a];
        upper[a] = checked.scene.terrain->footprintUpper()[a];
      }
    }
    maps_ = std::make_unique<InundationMaps<Dim>>(comm, mapSettings, offset, lower, upper, particleSpacing(sceneList),
                                                  referenceDensity(sceneList));
  }
  CheckpointState state;
  if (restartFile.empty()) {
    particles_ = buildScene<Dim>(comm, sceneList, kernel_);
    latticeEnd_ = checked.scene.latticeEnd;
  } else {
    std::error_code ec;
    if (std::filesystem::is_directory(restartFile, ec) || !std::filesystem::exists(restartFile, ec))
      throw InputError("--restart '" + restartFile +
                       "': " + (std::filesystem::is_directory(restartFile, ec) ? "is a directory" : "no such file") +
                       "; accepted: a checkpoint.h5 written by a run of this deck (Output/Checkpoint Interval)");
    try {
      particles_ = readCheckpoint<Dim>(restartFile, comm, state);
    } catch (const std::runtime_error& e) {
      throw InputError("--restart: " + std::string(e.what()) +
                       "; accepted: a checkpoint.h5 written by a run of this deck (Output/Checkpoint Interval)");
    }
    requireSameProvenance(state.provenance, restartProvenance(input_, kernel_), restartFile);
    restarted_ = true;
    time_ = state.time;
    step_ = state.step;
  }
  if (checked.movingWall) setUpMovingWall(*checked.movingWall, settings);
  domain_ = std::make_unique<ParticleDomain<Dim>>(*particles_, settings);
  if (restarted_ && particles_->hasField(fields::openBoundary)) {
    // Particles an open boundary discarded behind its buffer just before the
    // checkpoint; the run that wrote it dropped them in the rebuild after it.
    const ConstFieldView buffer = std::as_const(*particles_).field(fields::openBoundary);
    std::vector<GlobalId> discard;
    for (int i = 0; i < particles_->numOwned(); ++i)
      if (buffer(i) < 0.0) discard.push_back(particles_->id(i));
    domain_->discardAtNextRebuild(discard);
  }
  domain_->rebuild();
  if (!checked.openBoundaries.empty()) setUpOpenBoundaries(checked.openBoundaries, state.scalars);

  if (schemeName(schemeList) != "None") {
    const Point<Dim> gravity = gravityOf<Dim>(input_);
    const double g = length(gravity);
    const double rho0 = referenceDensity(input_.sublist("Scene"));
    const auto& probesList = input_.sublist("Probes");
    referenceHeight_ = restarted_ ? state.scalars.at("reference height") : probesList.get<double>("Reference Height");
    if (referenceHeight_ == 0.0) referenceHeight_ = fluidHeight();
    referenceVelocity_ = std::sqrt(2.0 * g * referenceHeight_);
    if (restarted_ && state.scalars.count("reference velocity"))
      referenceVelocity_ = state.scalars.at("reference velocity");

    const GuardOutcome guard = applyStabilityGuard(input_, schemeName(schemeList), kernel_.smoothingLength(),
                                                   referenceHeight_, referenceVelocity_);
    guardNotes_ = guard.notes;
    // The scheme sees the deck with the guard's alpha.
    Teuchos::ParameterList guarded = input_;
    guarded.sublist("Scheme").set("Density Relaxation", guard.densityRelaxation);
    // The fields the shared parts read (initial condition, probes, blow-up check, output), whatever the scheme.
    particles_->addField(fields::velocity, Dim);
    particles_->addField(fields::pressure);
    particles_->addField(fields::density);
    const SchemeSetup<Dim> setup{
        *particles_,      *domain_,  kernel_, guarded, rho0, gravity, particleSpacing(input_.sublist("Scene")),
        referenceHeight_, !closedBox};
    scheme_ = schemeRegistry().make<Dim>(schemeName(schemeList), setup);
    if (restarted_) {
      SchemeScalars scalars;  // the scheme's, kept as "scheme: NAME"
      for (const auto& [key, value] : state.scalars)
        if (key.rfind(schemeScalarPrefix, 0) == 0) scalars[key.substr(schemeScalarPrefix.size())] = value;
      scheme_->resume(scalars);  // the checkpoint holds the pressure (boundary rows included) and nu_t
    } else {
      if (sceneList.get<std::string>("Initial Pressure") == "Hydrostatic") setHydrostaticPressure(g);
      setInitialFlow(*particles_, sceneList);
      if (solitaryWave_) setSolitaryWaveVelocity<Dim>(*particles_, *solitaryWave_, g, latticeEnd_);
      if (movingWall_) movingWall_->setKinematics(*particles_, time_);
      for (const auto& b : openBoundaries_) b->setKinematics(*particles_, time_);
      domain_->updateGhosts({fields::velocity, fields::pressure});
      // Without gravity the flow's own initial speed is the reference (e.g. Taylor-Green's U).
      if (referenceVelocity_ == 0.0) referenceVelocity_ = maxFluidSpeed();
      scheme_->initialize();
    }

    const auto& output = input_.sublist("Output");
    for (const auto& name : output.get<Teuchos::Array<std::string>>("Snapshot Fields"))
      if (!particles_->hasField(name)) {
        std::string accepted;
        for (const auto& f : particles_->fieldNames()) accepted += (accepted.empty() ? "'" : ", '") + f + "'";
        throw InputError("parameter 'Nami/Output/Snapshot Fields' names '" + name + "', not a field of this run; " +
                         "accepted: " + accepted);
      }
    BuildingForceSetup buildingForces;
    if (checked.scene.terrain && checked.scene.terrain->hasTaggedSolids()) {
      buildingForces.buildings = checked.scene.terrain->buildingIds();
      buildingForces.indices = checked.scene.terrain->buildingIndices();
    } else if (checked.scene.obstacle) {
      buildingForces.buildings = {{0, "obstacle"}};  // (building index, name)
      buildingForces.indices = 1;
      buildingForces.boxLower.assign(checked.scene.obstacle->lower.begin(), checked.scene.obstacle->lower.end());
      buildingForces.boxUpper.assign(checked.scene.obstacle->upper.begin(), checked.scene.obstacle->upper.end());
      buildingForces.boxMargin = obstacleTagMargin * particleSpacing(sceneList);
    }
    if (!buildingForces.buildings.empty()) {
      const double dx = particleSpacing(sceneList);
      buildingForces.gradientScale = 1.0 / latticeGradientMoment(kernel_, dx);
      buildingForces.nu = input_.sublist("Physics").get<double>("Kinematic Viscosity");
      const double h = kernel_.smoothingLength();
      buildingForces.eta2 = schemeList.get<double>("Eta Squared Factor") * h * h;
      buildingForces.forceUnit = rho0 * g * std::pow(dx, Dim);
    }
    probes_ = std::make_unique<ProbeRecorder<Dim>>(probesList, particleSpacing(input_.sublist("Scene")), rho0, g,
                                                   referenceHeight_, buildingForces);
    // Only now, with the whole input valid and the scene built, is anything written.
    outputDirectory_ = output.get<std::string>("Directory");
    createOutputDirectory(*comm, outputDirectory_);
    probes_->open(outputDirectory_, comm, restarted_ ? time_ : -1.0);
    diagnostics_ = std::make_unique<RunDiagnostics>(outputDirectory_, probesList.get<double>("Sample Interval"), rho0,
                                                    comm, restarted_ ? time_ : -1.0);
    if (output.get<double>("Snapshot Interval") > 0.0) {
      const auto names = output.get<Teuchos::Array<std::string>>("Snapshot Fields");
      try {
        snapshots_ = std::make_unique<SnapshotWriter<Dim>>(outputDirectory_, "snapshot",
                                                           std::vector<std::string>(names.begin(), names.end()),
                                                           output.get<std::string>("Snapshot Precision") == "Single");
      } catch (const std::invalid_argument& e) {
        throw InputError("parameter 'Nami/Output/Snapshot Fields': " + std::string(e.what()));
      }
      if (restarted_) {
        snapshots_->resumeAfter(time_);
        nextSnapshot_ = state.scalars.at("next snapshot");
      }
    }
    if (maps_ && restarted_) {
      mapsResumed_ = maps_->resume(outputDirectory_, time_);
      if (!mapsResumed_)
        sceneNotes_.push_back("the inundation maps start afresh at t = " + std::to_string(time_) +
                              " s: " + outputDirectory_ +
                              "/inundation_state.h5 does not hold this grid at the checkpoint's time");
    }
  }
  setupSeconds_ = secondsSince(t0);
  setupPeakBytes_ = static_cast<double>(peakResidentBytes());
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;

template <int Dim>
double Simulation<Dim>::fluidHeight() const
{
  const ConstFieldView x = particles_->field(fields::position);
  const ConstFieldView kind = particles_->field(fields::kind);
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < particles_->numOwned(); ++i)
    if (kind(i) == fluidKind && particles_->id(i) < latticeEnd_) {
      lo = std::min(lo, x(i, Dim - 1));
      hi = std::max(hi, x(i, Dim - 1));
    }
  double gLo = 0.0, gHi = 0.0;
  Teuchos::reduceAll(*particles_->comm(), Teuchos::REDUCE_MIN, lo, Teuchos::outArg(gLo));
  Teuchos::reduceAll(*particles_->comm(), Teuchos::REDUCE_MAX, hi, Teuchos::outArg(gHi));
  return gHi - gLo + particleSpacing(input_.sublist("Scene"));
}

template <int Dim>
void Simulation<Dim>::setHydrostaticPressure(double gravity)
{
  const ConstFieldView x = std::as_const(*particles_).field(fields::position);
  const ConstFieldView kind = std::as_const(*particles_).field(fields::kind);
  const FieldView p = particles_->field(fields::pressure);
  double top = -1e300, globalTop = 0.0;
  for (int i = 0; i < particles_->numOwned(); ++i)
    if (kind(i) == fluidKind && particles_->id(i) < latticeEnd_) top = std::max(top, x(i, Dim - 1));
  Teuchos::reduceAll(*particles_->comm(), Teuchos::REDUCE_MAX, top, Teuchos::outArg(globalTop));
  globalTop += 0.5 * particleSpacing(input_.sublist("Scene"));
  const double rho0 = referenceDensity(input_.sublist("Scene"));
  for (int i = 0; i < particles_->numOwned(); ++i)
    if (kind(i) == fluidKind) {
      const double surface = solitaryWave_ ? solitaryWave_->surface(x(i, 0)) : globalTop;
      p(i) = rho0 * gravity * std::max(0.0, surface - x(i, Dim - 1));
    }
  domain_->updateGhosts({fields::pressure});
}

template <int Dim>
double Simulation<Dim>::maxFluidSpeed() const
{
  const ConstFieldView u = particles_->field(fields::velocity);
  const ConstFieldView kind = particles_->field(fields::kind);
  double max2 = 0.0;
  for (int i = 0; i < particles_->numOwned(); ++i) {
    if (kind(i) != fluidKind) continue;
    double s2 = 0.0;
    for (int a = 0; a < Dim; ++a) s2 += u(i, a) * u(i, a);
    if (s2 > max2) max2 = s2;  // NaN speeds are left to the blow-up check
  }
  double global = 0.0;
  Teuchos::reduceAll(*particles_->comm(), Teuchos::REDUCE_MAX, max2, Teuchos::outArg(global));
  return std::sqrt(global);
}

template <int Dim>
void Simulation<Dim>::run(std::ostream& log)
{
  if (scheme_)
    timeLoop(log);
  else
    reportParticleBlock(log);
}

template <int Dim>
void Simulation<Dim>::writeCheckpoint()
{
  CheckpointState state;
  state.time = time_;
  state.step = step_;
  state.scalars["reference height"] = referenceHeight_;
  state.scalars["reference velocity"] = referenceVelocity_;
  state.scalars["next snapshot"] = nextSnapshot_;
  for (const auto& [key, value] : scheme_->checkpointScalars()) state.scalars[schemeScalarPrefix + key] = value;
  for (const auto& b : openBoundaries_)
    for (const auto& [key, value] : b->checkpointScalars()) state.scalars[b->settings().path + ": " + key] = value;
  if (!openBoundaries_.empty()) state.scalars["next particle id"] = static_cast<double>(nextParticleId_);
  state.provenance = restartProvenance(input_, kernel_);
  {
    Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: checkpoint"));
    nami::writeCheckpoint(outputDirectory_ + "/" + checkpointFile, *particles_, state);
  }
  if (maps_) maps_->writeState(outputDirectory_, time_);  // a restart from this checkpoint takes them back
  writeMaps();
  // A restart begins with a fresh neighbour list; so does the run itself, so
  // that both continue with the same lists and the same bits.
  domain_->rebuild();
}

template <int Dim>
void Simulation<Dim>::timeLoop(std::ostream& log)
{
  const auto& comm = *particles_->comm();
  const bool root = comm.getRank() == 0;
  const auto& timeList = input_.sublist("Time");
  const auto& output = input_.sublist("Output");
  const double endTime = timeList.get<double>("End Time");
  const int maxSteps = timeList.get<int>("Maximum Steps");
  const double snapshotInterval = output.get<double>("Snapshot Interval");
  const int checkpointInterval = output.get<int>("Checkpoint Interval");
  const int progressInterval = output.get<int>("Progress Interval");
  const double g = length(gravityOf<Dim>(input_));
  const double nu = input_.sublist("Physics").get<double>("Kinematic Viscosity");
  const double rho0 = referenceDensity(input_.sublist("Scene"));
  const TimeStepControl control = TimeStepControl::fromParameters(timeList, referenceVelocity_);
  const auto& stability = input_.sublist("Stability");
  // The speed bound scales with the U_ref of the CFL rule (Time/Reference
  // Velocity, else sqrt(2 g H)); without one (no gravity, none given) there is none.
  const double speedBound = control.referenceVelocity > 0.0
                                ? stability.get<double>("Maximum Speed Ratio") * control.referenceVelocity
                                : std::numeric_limits<double>::infinity();
  const BlowUpBounds bounds{speedBound, stability.get<double>("Maximum Density Ratio") * rho0};

  if (maps_) maps_->sample(*particles_, time_);
  if (!restarted_) {
    probes_->sample(*particles_, *domain_, kernel_, time_);
    diagnostics_->sample(*particles_, time_);
    if (snapshots_) {
      snapshots_->write(*particles_, time_, step_);
      nextSnapshot_ = snapshotInterval;
    }
  }
  if (root)
    log << "Nami " << scheme_->name() << ", " << Dim << "D, " << comm.getSize() << " rank(s), "
        << particles_->numGlobal() << " particles, dx " << particleSpacing(input_.sublist("Scene"))
        << " m, from t = " << time_ << " s to " << endTime << " s (U_ref " << control.referenceVelocity << " m/s, H "
        << referenceHeight_ << " m)\n";
  if (root)
    for (const auto& note : sceneNotes_) log << "scene: " << note << "\n";
  if (root)
    for (const auto& note : guardNotes_) log << "stability guard: " << note << "\n";

  const auto t0 = Clock::now();
  const long firstStep = step_;
  const double startTime = time_;
  GlobalId removedSoFar = domain_->counters().removed;
  {
    const ConstFieldView kind = std::as_const(*particles_).field(fields::kind);
    long mine = 0;
    for (int i = 0; i < particles_->numOwned(); ++i) mine += kind(i) == fluidKind;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, mine, Teuchos::outArg(fluidAtStart_));
    removedAtStart_ = removedSoFar;
  }
  const double lostFluidWarning = stability.get<double>("Lost Fluid Warning");
  bool warnedLostFluid = false;
  GlobalId deletedSoFar = domain_->counters().deleted;
  if (root && deletedSoFar > 0 && !restarted_)
    log << "set-up: " << deletedSoFar
        << " fluid particle(s) of the scene lay beyond the outflow plane and were deleted\n";
  while (time_ < endTime * (1.0 - 1e-12) && (maxSteps == 0 || step_ - firstStep < maxSteps)) {
    double dt = 0.0;
    {
      Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: time step"));
      double eddy = 0.0;  // the last step's largest eddy viscosity bounds this step's viscous limit
      Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, scheme_->largestEddyViscosity(), Teuchos::outArg(eddy));
      dt = std::min(control.timeStep(kernel_.smoothingLength(), maxFluidSpeed(), nu + eddy, g),
                    scheme_->timeStepLimit());
    }
    // Spread the remainder over whole steps instead of ending on a sliver.
    const double remaining = endTime - time_;
    if (dt >= remaining)
      dt = remaining;
    else if (dt > 0.5 * remaining)
      dt = 0.5 * remaining;
    // A moving wall has the velocity that carries it over the step, and the
    // acceleration of the step's middle; it is moved to its end-time position
    // after the step (doc/theory.md section 14).
    if (movingWall_) movingWall_->setStepKinematics(*particles_, time_, time_ + dt);
    for (const auto& b : openBoundaries_) b->setStepKinematics(*particles_, time_, time_ + dt);
    const double particles = static_cast<double>(particles_->numGlobal());
    const StepReport report = scheme_->advance(dt);
    if (movingWall_) movingWall_->moveTo(*particles_, time_ + dt);
    if (sponge_) applySponge(*particles_, *sponge_, dt);
    time_ += dt;
    ++step_;
    totals_.steps++;
    totals_.particleSteps += particles;
    if (!openBoundaries_.empty()) {
      Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: open boundaries"));
      updateOpenBoundaries(time_);
    }
    totals_.solverIterations += report.iterations;
    totals_.maxSolverIterations = std::max(totals_.maxSolverIterations, report.iterations);
    if (report.residual > 0.0) totals_.iterativeSolver = true;

    BlowUp blowUp;
    {
      Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: blow-up check"));
      blowUp = checkForBlowUp(*particles_, bounds);
    }
    if (blowUp.found) {
      if (snapshots_) snapshots_->write(*particles_, time_, step_);
      writeMaps();
      std::ostringstream os;
      os << "blow-up at step " << step_ << ", t = " << time_ << " s: particle " << blowUp.id << ", " << blowUp.reason
         << (snapshots_ ? "; final snapshot written to " + snapshots_->snapshotPath(step_) : std::string());
      totals_.wallSeconds = secondsSince(t0);
      totals_.simulatedTime = time_ - startTime;
      RunSummary summary = summarize("blow-up", os.str());
      summary.set("blow-up particle", static_cast<long>(blowUp.id));
      reportSummary(summary, nullptr);
      throw BlowUpError(os.str());
    }
    if (domain_->counters().removed != removedSoFar) {
      if (root)
        log << "step " << step_ << ": " << domain_->counters().removed - removedSoFar
            << " particle(s) left the domain (or were excluded by the scheme) and were removed ("
            << domain_->counters().removed << " in all)\n";
      removedSoFar = domain_->counters().removed;
      if (!warnedLostFluid && lostFluidFraction() > lostFluidWarning) {
        warnedLostFluid = true;
        if (root)
          log << "warning: step " << step_ << ", t = " << time_ << " s: " << removedSoFar - removedAtStart_
              << " fluid particles have left the domain, " << 100.0 * lostFluidFraction()
              << " % of the fluid, above Stability/Lost Fluid Warning (" << 100.0 * lostFluidWarning
              << " %); the Domain box may be too small for the splash, or fluid passes through a wall "
                 "(Boundaries/Wall Contact, doc/theory.md)\n";
      }
    }
    deletedInLastStep_ = domain_->counters().deleted - deletedSoFar;
    deletedSoFar = domain_->counters().deleted;
    {
      Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: probes"));
      probes_->sample(*particles_, *domain_, kernel_, time_);
    }
    {
      Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: diagnostics"));
      diagnostics_->sample(*particles_, time_);
    }
    if (maps_) {
      Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: inundation maps"));
      maps_->sample(*particles_, time_);
    }
    if (snapshots_ && time_ >= nextSnapshot_ * (1.0 - 1e-12)) {
      Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: snapshot"));
      snapshots_->write(*particles_, time_, step_);
      while (nextSnapshot_ <= time_ * (1.0 + 1e-12)) nextSnapshot_ += snapshotInterval;
    }
    if (checkpointInterval > 0 && step_ % checkpointInterval == 0) writeCheckpoint();
    if (root && step_ % progressInterval == 0) {
      const double wall = secondsSince(t0);
      const double rate = totals_.particleSteps / wall;
      const double eta = wall * (endTime - time_) / std::max(time_ - startTime, 1e-300);
      log << "step " << step_ << "  t " << std::setprecision(5) << time_ << " / " << endTime << " s  dt "
          << std::setprecision(3) << dt << "  " << rate << " particle-steps/s  ETA " << std::setprecision(3) << eta
          << " s";
      if (report.residual > 0.0) log << "  solver " << report.iterations << " its";
      if (domain_->settings().outflow) log << "  outflow deleted " << deletedSoFar << " so far";
      if (!openBoundaries_.empty()) log << "  particles " << particles_->numGlobal();
      log << std::endl;
    }
  }
  writeMaps();
  totals_.wallSeconds = secondsSince(t0);
  totals_.simulatedTime = time_ - startTime;
  reportSummary(summarize("completed", ""), &log);
}

template <int Dim>
void Simulation<Dim>::writeMaps()
{
  if (!maps_) return;
  Teuchos::TimeMonitor tm(*Teuchos::TimeMonitor::getNewTimer("Nami: inundation maps"));
  maps_->write(outputDirectory_, time_);
}

template <int Dim>
void Simulation<Dim>::setUpMovingWall(const MovingWallSettings<Dim>& wall, const DomainSettings<Dim>& domain)
{
  const std::string path = "Nami/Boundaries/Moving Wall";
  movingWall_ = std::make_unique<MovingWall<Dim>>(wall);
  if (restarted_) {
    if (!particles_->hasField(fields::movingWall) || !particles_->hasField(fields::restPosition) ||
        !particles_->hasField(fields::wallAcceleration))
      throw InputError("parameter '" + path +
                       "/Enabled' = true, but the checkpoint was written by a run without "
                       "the moving wall; accepted: the deck of the run that wrote it");
    GlobalId mine = 0;
    const ConstFieldView moving = std::as_const(*particles_).field(fields::movingWall);
    for (int i = 0; i < particles_->numOwned(); ++i) mine += moving(i) != 0.0;
    Teuchos::reduceAll(*particles_->comm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(movingWallParticles_));
  } else {
    movingWallParticles_ = movingWall_->mark(*particles_);
  }
  if (movingWallParticles_ == 0)
    throw InputError("parameters '" + path +
                     "/Region Lower Corner' and 'Region Upper Corner' hold no wall or dummy "
                     "particle of the scene; accepted: a box around the wall that moves");
  const auto [lower, upper] = movingWall_->sweptBox(*particles_);
  for (int a = 0; a < Dim; ++a)
    if (lower[a] < domain.lower[a] || upper[a] > domain.upper[a])
      throw InputError("parameter '" + path + "/Motion': the moving wall's particles sweep " + numberText(lower[a]) +
                       " to " + numberText(upper[a]) + " on axis " + std::to_string(a) +
                       ", beyond the Domain ('Nami/Domain': " + numberText(domain.lower[a]) + " to " +
                       numberText(domain.upper[a]) +
                       "), where they would be removed; accepted: a Domain holding "
                       "the wall over its whole motion");
}

template <int Dim>
void Simulation<Dim>::setUpOpenBoundaries(const std::vector<OpenBoundarySettings<Dim>>& settings,
                                          const std::map<std::string, double>& scalars)
{
  for (const auto& s : settings) openBoundaries_.push_back(std::make_unique<OpenBoundary<Dim>>(s));
  if (restarted_) {
    if (!particles_->hasField(fields::openBoundary) || !particles_->hasField(fields::openBoundaryRest) ||
        !scalars.count("next particle id"))
      throw InputError("parameter '" + settings.front().path +
                       "/Enabled' = true, but the checkpoint was written by a run without open boundaries; "
                       "accepted: the deck of the run that wrote it");
    nextParticleId_ = static_cast<GlobalId>(scalars.at("next particle id"));
    for (const auto& b : openBoundaries_) {
      std::map<std::string, double> mine;
      const std::string prefix = b->settings().path + ": ";
      for (const auto& [key, value] : scalars)
        if (key.rfind(prefix, 0) == 0) mine[key.substr(prefix.size())] = value;
      try {
        b->restore(mine);
      } catch (const std::out_of_range&) {
        throw InputError("parameter '" + b->settings().path +
                         "/Enabled' = true, but the checkpoint holds no state of this open boundary; accepted: "
                         "the deck of the run that wrote it");
      }
    }
    return;
  }
  OpenBoundary<Dim>::addFields(*particles_);
  GlobalId largest = -1, mine = -1;
  for (int i = 0; i < particles_->numOwned(); ++i) mine = std::max(mine, particles_->id(i));
  Teuchos::reduceAll(*particles_->comm(), Teuchos::REDUCE_MAX, mine, Teuchos::outArg(largest));
  nextParticleId_ = largest + 1;
  const int rank = particles_->comm()->getRank();
  const auto owns = [&](const Point<Dim>& p) { return domain_->ownerOf(p) == rank; };
  std::vector<OpenBoundaryChanges<Dim>> changes;
  for (const auto& b : openBoundaries_) changes.push_back(b->start(*particles_, time_, nextParticleId_, owns));
  applyOpenBoundaryChanges(changes, time_);
}

template <int Dim>
void Simulation<Dim>::updateOpenBoundaries(double t)
{
  const int rank = particles_->comm()->getRank();
  const auto owns = [&](const Point<Dim>& p) { return domain_->ownerOf(p) == rank; };
  std::vector<OpenBoundaryChanges<Dim>> changes;
  for (const auto& b : openBoundaries_) changes.push_back(b->update(*particles_, t, nextParticleId_, owns));
  applyOpenBoundaryChanges(changes, t);
}

template <int Dim>
void Simulation<Dim>::applyOpenBoundaryChanges(std::vector<OpenBoundaryChanges<Dim>>& changes, double t)
{
  for (auto& c : changes)
    if (scheme_ && !c.becameFluid.empty()) scheme_->becameFluid(c.becameFluid);
  nami::applyOpenBoundaryChanges(*particles_, *domain_, openBoundaries_, changes, t);
}

template <int Dim>
void Simulation<Dim>::reportParticleBlock(std::ostream& log)
{
  const auto& comm = *particles_->comm();
  const bool root = comm.getRank() == 0;
  const auto t0 = Clock::now();
  computeSummationDensity(*particles_, domain_->neighbors(), kernel_);
  const double densitySeconds = secondsSince(t0);

  const double rho0 = referenceDensity(input_.sublist("Scene"));
  const Range neighbors = neighborCounts(*particles_, domain_->neighbors(), kernel_.support());
  const Range density = fieldRange(*particles_, fields::density, rho0);
  const GlobalId n = particles_->numGlobal();
  GlobalId maxGhosts = 0, ghosts = particles_->numGhosts();
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, ghosts, Teuchos::outArg(maxGhosts));
  double rss = static_cast<double>(peakResidentBytes()), rssAll = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, rss, Teuchos::outArg(rssAll));
  const double imbalance = domain_->imbalance();
  if (!root) return;

  log << std::setprecision(6);
  log << "Nami particle block: " << Dim << "D, " << comm.getSize() << " rank(s), " << n << " particles, dx "
      << particleSpacing(input_.sublist("Scene")) << " m, " << kernelTypeName(kernel_.type()) << " h "
      << kernel_.smoothingLength() << " m\n";
  log << "  decomposition: " << input_.sublist("Partition").get<std::string>("Method") << ", imbalance " << imbalance
      << " (max/mean owned), at most " << maxGhosts << " ghosts on a rank, " << domain_->counters().removed
      << " particles removed (left the domain)\n";
  log << "  neighbours within the support: min " << neighbors.min << ", mean " << neighbors.mean << ", max "
      << neighbors.max << "\n";
  log << "  summation density / rho0: min " << density.min << ", mean " << density.mean << ", max " << density.max
      << "\n";
  log << "  time: set-up (scene + first rebuild) " << setupSeconds_ << " s, density pass " << densitySeconds
      << " s; peak memory " << rssAll / static_cast<double>(n) << " bytes/particle (all ranks' RSS)\n";
}

template <int Dim>
RunSummary Simulation<Dim>::summarize(const std::string& status, const std::string& message) const
{
  const auto& comm = *particles_->comm();
  double rss[3] = {static_cast<double>(peakResidentBytes()), 0.0, setupPeakBytes_ - startupPeakBytes_};
  rss[1] = rss[0] - startupPeakBytes_;
  double rssAll[3] = {0.0, 0.0, 0.0};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 3, rss, rssAll);
  double held[4] = {static_cast<double>(particles_->bytes() + domain_->neighbors().bytes()),
                    static_cast<double>(scheme_->bytes()), static_cast<double>(domain_->neighbors().bytes()),
                    static_cast<double>(scratchPoolBytes())};
  double heldAll[4] = {0.0, 0.0, 0.0, 0.0};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 4, held, heldAll);
  const double n = static_cast<double>(particles_->numGlobal());
  const long steps = std::max<long>(totals_.steps, 1);
  const auto& timeList = input_.sublist("Time");
  // The decomposition at the end: owned fluid and ghosts on the busiest rank against the mean.
  const ConstFieldView kind = particles_->field(fields::kind);
  double perRank[2] = {0.0, static_cast<double>(particles_->numGhosts())};
  for (int i = 0; i < particles_->numOwned(); ++i) perRank[0] += kind(i) == static_cast<double>(ParticleKind::Fluid);
  double rankMax[2] = {0.0, 0.0}, rankSum[2] = {0.0, 0.0};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 2, perRank, rankMax);
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 2, perRank, rankSum);
  const double workImbalance = domain_->imbalance();

  RunSummary s;
  s.set("status", status);
  s.set("message", message);
  s.set("scheme", scheme_->name());
  s.set("dimension", static_cast<long>(Dim));
  s.set("ranks", static_cast<long>(comm.getSize()));
  s.set("particles", static_cast<long>(particles_->numGlobal()));
  s.set("particle spacing", particleSpacing(input_.sublist("Scene")));
  s.set("smoothing length", kernel_.smoothingLength());
  s.set("cfl number", timeList.get<double>("CFL Number"));
  s.set("fixed time step", timeList.get<double>("Fixed Time Step"));
  std::string notes;
  for (const auto& n : guardNotes_) notes += (notes.empty() ? "" : " | ") + n;
  s.set("stability guard", notes);
  s.set("kinematic viscosity", input_.sublist("Physics").get<double>("Kinematic Viscosity"));
  s.set("turbulence model", input_.sublist("Physics").get<std::string>("Turbulence Model"));
  s.set("particle shifting", input_.sublist("Physics").get<std::string>("Particle Shifting"));
  for (const auto& [key, value] : scheme_->summary()) std::visit([&, k = key](const auto& v) { s.set(k, v); }, value);
  s.set("reference velocity", referenceVelocity_);
  s.set("steps", totals_.steps);
  s.set("final time", time_);
  s.set("simulated time", totals_.simulatedTime);
  s.set("mean time step", totals_.simulatedTime / static_cast<double>(steps));
  s.set("wall seconds", totals_.wallSeconds);
  s.set("setup seconds", setupSeconds_);
  s.set("particle-steps per second", totals_.particleSteps / std::max(totals_.wallSeconds, 1e-300));
  s.set("wall seconds per step", totals_.wallSeconds / static_cast<double>(steps));
  s.set("wall seconds per simulated second", totals_.wallSeconds / std::max(totals_.simulatedTime, 1e-300));
  s.set("peak bytes per particle", rssAll[0] / n);
  s.set("peak bytes per particle above start-up", rssAll[1] / n);
  s.set("set-up peak bytes per particle above start-up", rssAll[2] / n);
  s.set("held bytes per particle", heldAll[0] / n);
  s.set("solver bytes per particle", heldAll[1] / n);
  s.set("neighbour list bytes per particle", heldAll[2] / n);
  s.set("pass scratch bytes per particle", heldAll[3] / n);
  s.set("neighbour-list rebuilds", static_cast<long>(domain_->counters().rebuilds));
  s.set("partition method", input_.sublist("Partition").get<std::string>("Method"));
  s.set("repartitions", static_cast<long>(domain_->counters().repartitions));
  s.set("work imbalance", workImbalance);
  s.set("fluid imbalance", rankSum[0] > 0.0 ? rankMax[0] * comm.getSize() / rankSum[0] : 1.0);
  s.set("largest ghosts on a rank", static_cast<long>(rankMax[1]));
  s.set("ghosts per owned particle", rankSum[1] / n);
  s.set("particles removed", static_cast<long>(domain_->counters().removed));
  s.set("fluid lost fraction", lostFluidFraction());
  s.set("lost fluid warning", input_.sublist("Stability").get<double>("Lost Fluid Warning"));
  s.set("particles deleted at the outflow plane", static_cast<long>(domain_->counters().deleted));
  if (movingWall_) {
    s.set("moving wall particles", static_cast<long>(movingWallParticles_));
    s.set("moving wall displacement", movingWall_->settings().motion->displacement(time_));
  }
  for (const auto& b : openBoundaries_) {
    const std::string name = b->settings().path.substr(b->settings().path.rfind('/') + 1);
    const OpenBoundaryCounters& c = b->counters();
    s.set(name + ": particles created", static_cast<long>(c.created));
    s.set(name + ": handed to the fluid", static_cast<long>(c.handedToFluid));
    s.set(name + ": taken from the fluid", static_cast<long>(c.takenFromFluid));
    s.set(name + ": discarded", static_cast<long>(c.discarded));
    s.set(name + ": scene fluid replaced", static_cast<long>(c.sceneFluid));
    s.set(name + ": buffer particles", static_cast<long>(b->bufferParticles(*particles_)));
  }
  for (const auto& [key, value] : probes_->runUpMaxima()) s.set(key, value);
  for (const auto& [key, value] : probes_->buildingForcePeaks()) s.set(key, value);
  s.set("mean solver iterations", static_cast<double>(totals_.solverIterations) / static_cast<double>(steps));
  s.set("max solver iterations", static_cast<long>(totals_.maxSolverIterations));
  return s;
}

template <int Dim>
void Simulation<Dim>::reportSummary(const RunSummary& summary, std::ostream* log)
{
  const auto& comm = *particles_->comm();
  const std::string error =
      rootActionError(comm, comm.getRank() == 0, [&] { summary.write(outputDirectory_ + "/summary.json"); });
  if (!error.empty()) throw std::runtime_error(error);
  if (comm.getRank() == 0) {
    if (log) {
      const auto get = [&](const std::string& key) {
        for (const auto& [k, v] : summary.entries())
          if (k == key) {
            if (const auto* d = std::get_if<double>(&v)) return *d;
            if (const auto* l = std::get_if<long>(&v)) return static_cast<double>(*l);
          }
        return 0.0;
      };
      auto& out = *log;
      out << std::setprecision(4);
      out << "Nami run summary: " << scheme_->name() << ", " << Dim << "D, " << comm.getSize() << " rank(s)\n";
      out << "  particles " << particles_->numGlobal() << ", steps " << totals_.steps << ", simulated time "
          << totals_.simulatedTime << " s, wall time " << totals_.wallSeconds << " s (set-up " << setupSeconds_
          << " s)\n";
      out << "  particle-steps/s " << get("particle-steps per second") << ", wall time per step "
          << get("wall seconds per step") << " s\n";
      out << "  peak memory " << get("peak bytes per particle")
          << " bytes/particle (sum of ranks' peak RSS over particles), "
          << get("peak bytes per particle above start-up") << " above the start-up footprint (libraries, MPI), "
          << get("set-up peak bytes per particle above start-up")
          << " by the end of the set-up; held: fields and neighbour list " << get("held bytes per particle")
          << " (the list " << get("neighbour list bytes per particle")
          << "), scheme (pressure rows, solver, stored pair geometry) " << get("solver bytes per particle")
          << ", the passes' scratch " << get("pass scratch bytes per particle") << " bytes/particle\n";
      if (comm.getSize() > 1)
        out << "  decomposition: " << input_.sublist("Partition").get<std::string>("Method") << ", "
            << domain_->counters().repartitions << " partition(s); at the end, work max/mean " << get("work imbalance")
            << ", owned fluid max/mean " << get("fluid imbalance") << ", ghosts " << get("ghosts per owned particle")
            << " per owned particle (at most " << get("largest ghosts on a rank") << " on a rank)\n";
      out << "  neighbour-list rebuilds " << domain_->counters().rebuilds << ", particles removed (left the domain) "
          << domain_->counters().removed << " (" << 100.0 * get("fluid lost fraction") << " % of the fluid"
          << (get("fluid lost fraction") > get("lost fluid warning") ? ", above Stability/Lost Fluid Warning" : "")
          << ")";
      if (domain_->settings().outflow) out << ", deleted at the outflow plane " << domain_->counters().deleted;
      if (domain_->grid().periodicBox().any())
        out << ", wrapped across a periodic face " << domain_->counters().wrapped;
      out << "\n";
      for (const auto& b : openBoundaries_) {
        const OpenBoundaryCounters& c = b->counters();
        out << "  " << b->settings().path.substr(b->settings().path.rfind('/') + 1) << ": " << c.created
            << " buffer particles created, " << c.handedToFluid << " handed to the fluid, " << c.takenFromFluid
            << " taken from it, " << c.discarded << " discarded\n";
      }
      if (totals_.iterativeSolver)
        out << "  pressure solver iterations: mean " << get("mean solver iterations") << ", max "
            << totals_.maxSolverIterations << "\n";
      out << "  output in " << outputDirectory_ << "/";
      for (const auto& f : probes_->files()) out << " " << f;
      out << " " << diagnostics_->fileName() << " summary.json";
      if (snapshots_) out << " " << std::filesystem::path(snapshots_->indexPath()).filename().string() << " (ParaView)";
      if (maps_) {
        out << "\n  inundation maps (" << maps_->grid().columns << " x " << maps_->grid().rows << " cells of "
            << maps_->grid().cell << " m, " << maps_->samples() << " samples" << (mapsResumed_ ? ", resumed" : "")
            << "):";
        for (const auto& f : maps_->files()) out << " " << f;
      }
      out << "\n";
    }
  }
  if (log) Teuchos::TimeMonitor::summarize(*log, false, true, false);
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(Simulation)

}  // namespace nami
