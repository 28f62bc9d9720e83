#include "schemes/ProjectionStep.hpp"

#include <algorithm>

#include <Teuchos_TimeMonitor.hpp>

#include "operators/EddyViscosity.hpp"
#include "operators/FreeSurface.hpp"
#include "operators/NeighborLoop.hpp"
#include "operators/PressureGradient.hpp"
#include "operators/SummationDensity.hpp"
#include "operators/Viscosity.hpp"
#include "schemes/BoundaryPressure.hpp"

namespace nami {

namespace {
Teuchos::Time& timer(const char* phase)
{
  return *Teuchos::TimeMonitor::getNewTimer(phase);
}
constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);
}  // namespace

template <int Dim>
ProjectionStep<Dim>::ProjectionStep(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain, const Kernel<Dim>& kernel,
                                    const ProjectionSettings<Dim>& settings,
                                    std::unique_ptr<PressureSolver<Dim>> solver)
    : particles_(particles),
      domain_(domain),
      kernel_(kernel),
      settings_(settings),
      poisson_(settings.poisson, kernel),
      solver_(std::move(solver)),
      eta2_(settings.poisson.etaSquaredFactor * kernel.smoothingLength() * kernel.smoothingLength()),
      laplacianMoment_(latticeLaplacianMoment(kernel, settings.particleSpacing, eta2_))
{
  particles_.addField(fields::velocity, Dim);
  particles_.addField(fields::pressure);
  particles_.addField(fields::density);
  if (turbulent()) particles_.addField(fields::eddyViscosity);
}

template <int Dim>
bool ProjectionStep<Dim>::refreshNeighbours()
{
  Teuchos::TimeMonitor t(timer("Nami: neighbours (rebuild or ghost refresh)"));
  if (domain_.needsRebuild()) {
    // Stale after the rebuild and made again in this step: freed first, so
    // that the migration's peak memory does not include them. The pair
    // geometry keeps its storage for the next compute(): where it is stored
    // it outweighs what the migration adds, and the storage made again at
    // every rebuild would be faulted in again each time.
    poisson_.release();
    pairs_.invalidate();
    solver_->releaseForRebuild();
    domain_.rebuild();
    return true;
  }
  if (turbulent())
    domain_.updateGhosts({fields::position, fields::velocity, fields::pressure, fields::eddyViscosity});
  else
    domain_.updateGhosts({fields::position, fields::velocity, fields::pressure});
  return false;
}

template <int Dim>
NeighborLoop<Dim> ProjectionStep<Dim>::pairLoop() const
{
  return NeighborLoop<Dim>(domain_.neighbors(), std::as_const(particles_).field(fields::position), kernel_, &pairs_);
}

template <int Dim>
void ProjectionStep<Dim>::computeDensity()
{
  const NeighborLoop<Dim> loop = pairLoop();
  {
    Teuchos::TimeMonitor t(timer("Nami: density"));
    computeSummationDensity(particles_, domain_.neighbors(), kernel_, DensityRows::Fluid, &pairs_);
    const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
    const FieldView rho = particles_.field(fields::density);
    for (int i = 0; i < particles_.numOwned(); ++i)
      if (kind(i) != fluidKind) rho(i) = settings_.poisson.referenceDensity;
    if (settings_.surfaceDivergenceRatio <= 0.0) {
      domain_.updateGhosts({fields::density});
    } else {
      markFreeSurface(particles_, loop, settings_.surfaceDivergenceRatio, settings_.gradientScale,
                      settings_.poisson.referenceDensity);
      domain_.updateGhosts({fields::density, fields::freeSurface});
    }
  }
  const KernelCorrectionSettings& correction = settings_.kernelCorrection;
  if (!correction.any()) return;
  // The tensors need the volumes m_j / rho_j of the ghosts: after the density's refresh.
  Teuchos::TimeMonitor t(timer("Nami: kernel correction"));
  const KernelCorrectionReport r =
      computeKernelCorrection(particles_, loop, correction, eta2_, 1.0 / settings_.gradientScale, laplacianMoment_);
  correctionTotals_.fluidRows += r.fluidRows;
  correctionTotals_.floored += r.floored;
  if (correction.laplacian) domain_.updateGhosts({fields::laplacianCorrection});
}

template <int Dim>
void ProjectionStep<Dim>::initialize()
{
  computeDensity();
  const double anyStep = 1.0;  // boundary rows do not depend on dt
  poisson_.prepare(particles_, domain_.neighbors(), anyStep);
  applyBoundaryPressure(particles_, domain_, poisson_);
  if (turbulent()) {  // nu_t of the initial flow, for the first step (Viscosity.hpp)
    const NeighborLoop<Dim> loop = pairLoop();
    largestEddyViscosity_ = computeSmagorinskyViscosity(particles_, loop, smagorinsky());
    domain_.updateGhosts({fields::eddyViscosity});
  }
}

template <int Dim>
void ProjectionStep<Dim>::resume()
{
  computeDensity();
  if (!turbulent()) return;
  const ConstFieldView nuT = std::as_const(particles_).field(fields::eddyViscosity);
  largestEddyViscosity_ = 0.0;
  for (int i = 0; i < particles_.numOwned(); ++i) largestEddyViscosity_ = std::max(largestEddyViscosity_, nuT(i));
}

template <int Dim>
void ProjectionStep<Dim>::predictVelocity(double dt)
{
  Teuchos::TimeMonitor t(timer("Nami: predictor (gravity, viscosity)"));
  // Viscosity first, from u^n on owned and ghost particles alike; then gravity (seed eqs. 4-5).
  if (settings_.kinematicViscosity > 0.0 || turbulent()) {
    const NeighborLoop<Dim> loop = pairLoop();
    if (turbulent())
      largestEddyViscosity_ =
          addTurbulentViscousVelocityChange(particles_, loop, settings_.kinematicViscosity, eta2_, dt, smagorinsky(),
                                            settings_.kernelCorrection.laplacian);
    else
      addViscousVelocityChange(particles_, loop, settings_.kinematicViscosity, eta2_, dt,
                               settings_.kernelCorrection.laplacian);
  }
  const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
  const FieldView u = particles_.field(fields::velocity);
  for (int i = 0; i < particles_.numOwned(); ++i)
    if (kind(i) == fluidKind)
      for (int a = 0; a < Dim; ++a) u(i, a) += dt * settings_.poisson.gravity[a];
  domain_.updateGhosts({fields::velocity});
}

template <int Dim>
void ProjectionStep<Dim>::movePositions(double dt)
{
  const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
  const ConstFieldView u = std::as_const(particles_).field(fields::velocity);
  const FieldView x = particles_.field(fields::position);
  for (int i = 0; i < particles_.numOwned(); ++i)
    if (kind(i) == fluidKind)
      for (int a = 0; a < Dim; ++a) x(i, a) += dt * u(i, a);  // seed eq. (8)
  pairs_.invalidate();
}

template <int Dim>
bool ProjectionStep<Dim>::shiftParticles(double dt)
{
  if (settings_.shifting.coefficient <= 0.0) return false;
  // The list checked against the moved particles (rebuilt if needed), their
  // ghosts' position, velocity and pressure refreshed; density is this step's.
  // The next step's refresh sees the shift in the displacement since the rebuild.
  const bool rebuilt = refreshNeighbours();
  Teuchos::TimeMonitor t(timer("Nami: particle shifting"));
  FickianShiftParameters shift;
  static_cast<ShiftingSettings&>(shift) = settings_.shifting;
  shift.spacing = settings_.particleSpacing;
  shift.referenceDensity = settings_.poisson.referenceDensity;
  shift.surfaceDensity = settings_.poisson.surfaceDensityRatio * settings_.poisson.referenceDensity;
  shift.gradientScale = settings_.gradientScale;
  const NeighborLoop<Dim> loop(domain_.neighbors(), particles_.field(fields::position), kernel_);
  accumulate(shiftTotals_, applyFickianShift(particles_, loop, shift, dt));
  return rebuilt;
}

template <int Dim>
StepReport ProjectionStep<Dim>::advance(double dt)
{
  StepReport report;
  report.rebuilt = refreshNeighbours();
  if (settings_.pairGeometry == PairGeometryStorage::Stored) {
    Teuchos::TimeMonitor t(timer("Nami: pair geometry"));
    pairs_.compute(domain_.neighbors(), std::as_const(particles_).field(fields::position), kernel_,
                   std::as_const(particles_).field(fields::kind));
  }
  computeDensity();
  predictVelocity(dt);
  {
    Teuchos::TimeMonitor t(timer("Nami: pressure Poisson rows"));
    poisson_.prepare(particles_, domain_.neighbors(), dt, solver_->usesPressureSums(), &pairs_);
  }
  {
    Teuchos::TimeMonitor t(timer("Nami: pressure solve"));
    // Any rebuild since the last solve (also one forced at a checkpoint) changes the pattern.
    const bool patternChanged = domain_.counters().rebuilds != seenRebuilds_;
    seenRebuilds_ = domain_.counters().rebuilds;
    const PressureSolveStats stats = solver_->solve(particles_, domain_, poisson_, patternChanged);
    report.iterations = stats.iterations;
    report.residual = stats.residual;
  }
  {
    Teuchos::TimeMonitor t(timer("Nami: corrector and positions"));
    const NeighborLoop<Dim> loop = pairLoop();
    applyPressureCorrection(particles_, loop, dt, settings_.gradientScale, settings_.kernelCorrection.gradient);
    wallContacts_ += applyWallContact(particles_, loop, settings_.wallContact);
    movePositions(dt);
  }
  if (shiftParticles(dt)) report.rebuilt = true;
  return report;
}

template <int Dim>
SmagorinskyModel ProjectionStep<Dim>::smagorinsky() const
{
  return SmagorinskyModel{settings_.smagorinskyConstant, settings_.particleSpacing, settings_.gradientScale};
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(ProjectionStep)

}  // namespace nami
