#include "wcsph/WcsphScheme.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_TimeMonitor.hpp>

#include "operators/NeighborLoop.hpp"

namespace nami {

namespace {
constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);
const std::string previousVelocity = "velocity at the previous step";
const std::string previousDensity = "density at the previous step";

Teuchos::Time& timer(const char* phase)
{
  return *Teuchos::TimeMonitor::getNewTimer(phase);
}
}  // namespace

template <int Dim>
WcsphScheme<Dim>::WcsphScheme(const SchemeSetup<Dim>& setup, const WcsphSettings& settings)
    : particles_(setup.particles),
      domain_(setup.domain),
      kernel_(setup.kernel),
      settings_(settings),
      gravity_(setup.gravity)
{
  // Verlet's second sequence travels with the particles when they migrate
  // and is checkpointed with them.
  particles_.addField(previousVelocity, Dim);
  particles_.addField(previousDensity);
}

template <int Dim>
bool WcsphScheme<Dim>::refreshNeighbours()
{
  Teuchos::TimeMonitor t(timer("Nami: neighbours (rebuild or ghost refresh)"));
  if (domain_.needsRebuild()) {
    domain_.rebuild();
    return true;
  }
  domain_.updateGhosts({fields::position, fields::velocity, fields::density});
  return false;
}

template <int Dim>
void WcsphScheme<Dim>::initialize()
{
  // The density of the initial pressure (hydrostatic, or 0), and the
  // previous step's sequence equal to the first.
  const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
  const ConstFieldView p = std::as_const(particles_).field(fields::pressure);
  const ConstFieldView u = std::as_const(particles_).field(fields::velocity);
  const FieldView rho = particles_.field(fields::density);
  const FieldView uPrev = particles_.field(previousVelocity);
  const FieldView rhoPrev = particles_.field(previousDensity);
  for (int i = 0; i < particles_.numOwned(); ++i) {
    rho(i) = kind(i) == fluidKind ? settings_.state.density(p(i)) : settings_.state.referenceDensity;
    rhoPrev(i) = rho(i);
    for (int a = 0; a < Dim; ++a) uPrev(i, a) = u(i, a);
  }
  domain_.updateGhosts({fields::density});
  applyEquationOfState();
  extrapolateWallPressure();
}

template <int Dim>
SchemeScalars WcsphScheme<Dim>::checkpointScalars() const
{
  double all[2] = {0.0, 0.0};
  const double mine[2] = {largestAcceleration_, largestSpeed_};
  Teuchos::reduceAll(*particles_.comm(), Teuchos::REDUCE_MAX, 2, mine, all);
  return {{"steps", static_cast<double>(steps_)},
          {"largest acceleration", all[0]},
          {"largest speed", all[1]},
          {"particles excluded by density", static_cast<double>(excludedTotal())}};
}

template <int Dim>
void WcsphScheme<Dim>::resume(const SchemeScalars& scalars)
{
  // Every rank continues with the global maxima: timeStepLimit() reduces them again to the same values.
  steps_ = static_cast<long>(scalars.at("steps"));
  largestAcceleration_ = scalars.at("largest acceleration");
  largestSpeed_ = scalars.at("largest speed");
  // The total so far, held by rank 0 so that the next sum counts it once.
  const auto excluded = scalars.find("particles excluded by density");
  excluded_ =
      excluded != scalars.end() && particles_.comm()->getRank() == 0 ? static_cast<GlobalId>(excluded->second) : 0;
  // The checkpoint holds both sequences; the pressure of the walls follows.
  domain_.updateGhosts({fields::position, fields::velocity, fields::density});
  applyEquationOfState();
  extrapolateWallPressure();
}

template <int Dim>
void WcsphScheme<Dim>::applyEquationOfState()
{
  const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
  const ConstFieldView rho = std::as_const(particles_).field(fields::density);
  const FieldView p = particles_.field(fields::pressure);
  for (int i = 0; i < particles_.numLocal(); ++i)
    if (kind(i) == fluidKind) p(i) = settings_.state.pressure(rho(i));
}

template <int Dim>
void WcsphScheme<Dim>::extrapolateWallPressure()
{
  Teuchos::TimeMonitor t(timer("Nami: wall pressure"));
  const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
  const FieldView rho = particles_.field(fields::density);
  const FieldView p = particles_.field(fields::pressure);
  const NeighborLoop<Dim> loop(domain_.neighbors(), particles_.field(fields::position), kernel_);
  const auto isFluid = [&](int j) { return kind(j) == fluidKind; };
  // A moving wall's particles carry its acceleration a_w: (g - a_w) as in Adami et al. (2012), eq. 27.
  const bool movingWalls = particles_.hasField(fields::wallAcceleration);
  const ConstFieldView wallAcceleration =
      movingWalls ? std::as_const(particles_).field(fields::wallAcceleration) : ConstFieldView{};
  for (int i = 0; i < particles_.numOwned(); ++i) {
    if (kind(i) == fluidKind) continue;
    double sumW = 0.0, sumPW = 0.0, sumRhoRW = 0.0;
    Point<Dim> g = gravity_;
    if (movingWalls)
      for (int a = 0; a < Dim; ++a) g[a] -= wallAcceleration(i, a);
    loop.forEachValueAmong(i, isFluid, [&](int j, const double* rij, double, double w) {
      double gr = 0.0;
      for (int a = 0; a < Dim; ++a) gr += g[a] * rij[a];  // (g - a_w) . (x_w - x_f)
      sumW += w;
      sumPW += p(j) * w;
      sumRhoRW += rho(j) * gr * w;
    });
    p(i) = sumW > 0.0 ? (sumPW + sumRhoRW) / sumW : 0.0;
    rho(i) = settings_.state.density(std::max(p(i), -0.9 * settings_.state.stiffness()));
  }
  domain_.updateGhosts({fields::pressure, fields::density});
}

template <int Dim>
void WcsphScheme<Dim>::computeRates()
{
  Teuchos::TimeMonitor t(timer("Nami: WCSPH interactions"));
  const int n = particles_.numOwned();
  const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
  const ConstFieldView mass = std::as_const(particles_).field(fields::mass);
  const ConstFieldView rho = std::as_const(particles_).field(fields::density);
  const ConstFieldView p = std::as_const(particles_).field(fields::pressure);
  const ConstFieldView u = std::as_const(particles_).field(fields::velocity);
  const NeighborLoop<Dim> loop(domain_.neighbors(), particles_.field(fields::position), kernel_);
  const double h = kernel_.smoothingLength();
  const double c0 = settings_.state.soundSpeed;
  const double rho0 = settings_.state.referenceDensity;
  const double eta2 = settings_.etaSquaredFactor * h * h;
  const double viscous = settings_.artificialViscosity * h * c0;  // alpha h c0
  const double diffusion = 2.0 * settings_.densityDiffusion * h * c0;
  const double nu2 = 2.0 * settings_.kinematicViscosity;
  // rho^H_ji to first order in rho0 g (z_i - z_j) / B (at most ~1e-3 across a
  // support with c0 >= 10 sqrt(g H)): rho0 g . (x_j - x_i) / c0^2.
  const double hydrostatic = rho0 / (c0 * c0);
  acceleration_.assign(static_cast<std::size_t>(n) * Dim, 0.0);
  densityRate_.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    if (kind(i) != fluidKind) continue;
    double a[Dim] = {};
    double drho = 0.0;
    const double pi = p(i), rhoi = rho(i);
    loop.forEachPair(i, [&](int j, const double* rij, double r, double F) {
      const double rhoj = rho(j), mj = mass(j);
      double uij[Dim], ur = 0.0;
      for (int d = 0; d < Dim; ++d) {
        uij[d] = u(i, d) - u(j, d);
        ur += uij[d] * rij[d];
      }
      const double r2 = r * r;
      double c = -mj * (pi + p(j)) / (rhoi * rhoj) * F;  // times r_ij: - m_j (P_i + P_j)/(rho_i rho_j) grad W
      if (ur < 0.0) c += mj * viscous * ur / (0.5 * (rhoi + rhoj) * (r2 + eta2)) * F;
      for (int d = 0; d < Dim; ++d) a[d] += c * rij[d];
      const double vj = mj / rhoj;
      if (nu2 > 0.0) {
        const double cv = vj * nu2 * F * r2 / (r2 + eta2);
        for (int d = 0; d < Dim; ++d) a[d] += cv * uij[d];
      }
      drho += mj * ur * F;  // m_j u_ij . grad_i W_ij
      if (kind(j) == fluidKind) {
        double gx = 0.0;  // g . (x_j - x_i)
        for (int d = 0; d < Dim; ++d) gx -= gravity_[d] * rij[d];
        // (r_ji . grad_i W_ij) / r^2 = -F
        drho -= diffusion * (rhoj - rhoi - hydrostatic * gx) * F * vj;
      }
    });
    for (int d = 0; d < Dim; ++d) acceleration_[i * Dim + d] = a[d] + gravity_[d];
    densityRate_[i] = drho;
  }
}

template <int Dim>
StepReport WcsphScheme<Dim>::advance(double dt)
{
  StepReport report;
  report.rebuilt = refreshNeighbours();
  applyEquationOfState();
  extrapolateWallPressure();
  computeRates();
  Teuchos::TimeMonitor t(timer("Nami: WCSPH Verlet update"));
  const bool euler = steps_ % settings_.eulerInterval == 0;
  const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
  const FieldView x = particles_.field(fields::position);
  const FieldView u = particles_.field(fields::velocity);
  const FieldView rho = particles_.field(fields::density);
  const FieldView uPrev = particles_.field(previousVelocity);
  const FieldView rhoPrev = particles_.field(previousDensity);
  largestAcceleration_ = 0.0;
  largestSpeed_ = 0.0;
  for (int i = 0; i < particles_.numOwned(); ++i) {
    if (kind(i) != fluidKind) continue;
    double a2 = 0.0, u2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double ai = acceleration_[i * Dim + d];
      x(i, d) += dt * u(i, d) + 0.5 * dt * dt * ai;
      const double next = euler ? u(i, d) + dt * ai : uPrev(i, d) + 2.0 * dt * ai;
      uPrev(i, d) = u(i, d);
      u(i, d) = next;
      a2 += ai * ai;
      u2 += next * next;
    }
    const double next = euler ? rho(i) + dt * densityRate_[i] : rhoPrev(i) + 2.0 * dt * densityRate_[i];
    rhoPrev(i) = rho(i);
    rho(i) = next;
    largestAcceleration_ = std::max(largestAcceleration_, std::sqrt(a2));
    largestSpeed_ = std::max(largestSpeed_, std::sqrt(u2));
  }
  excludeOutOfRange();
  applyEquationOfState();  // the new density's pressure, for the probes and the output
  ++steps_;
  return report;
}

template <int Dim>
void WcsphScheme<Dim>::becameFluid(const std::vector<int>& owned)
{
  const ConstFieldView u = std::as_const(particles_).field(fields::velocity);
  const ConstFieldView rho = std::as_const(particles_).field(fields::density);
  const FieldView uPrev = particles_.field(previousVelocity);
  const FieldView rhoPrev = particles_.field(previousDensity);
  for (int i : owned) {
    for (int d = 0; d < Dim; ++d) uPrev(i, d) = u(i, d);
    rhoPrev(i) = rho(i);
  }
}

template <int Dim>
GlobalId WcsphScheme<Dim>::excludedTotal() const
{
  GlobalId all = 0;
  Teuchos::reduceAll(*particles_.comm(), Teuchos::REDUCE_SUM, excluded_, Teuchos::outArg(all));
  return all;
}

template <int Dim>
void WcsphScheme<Dim>::excludeOutOfRange()
{
  if (settings_.densityLower == 0.0 && settings_.densityUpper == 0.0) return;
  const DomainSettings<Dim>& box = domain_.settings();
  int axis = -1;  // beyond the box on an axis that does not wrap around
  for (int a = Dim - 1; a >= 0 && axis < 0; --a)
    if (!box.periodic[a]) axis = a;
  if (axis < 0) return;  // a box periodic on every axis has nowhere to put them
  const double rho0 = settings_.state.referenceDensity;
  const double lower = settings_.densityLower * rho0, upper = settings_.densityUpper * rho0;
  const ConstFieldView kind = std::as_const(particles_).field(fields::kind);
  const FieldView x = particles_.field(fields::position);
  const FieldView u = particles_.field(fields::velocity);
  const FieldView rho = particles_.field(fields::density);
  const FieldView uPrev = particles_.field(previousVelocity);
  const FieldView rhoPrev = particles_.field(previousDensity);
  for (int i = 0; i < particles_.numOwned(); ++i) {
    if (kind(i) != fluidKind || (rho(i) >= lower && rho(i) <= upper)) continue;
    x(i, axis) = box.upper[axis] + 2.0 * (box.support + box.skin);
    for (int a = 0; a < Dim; ++a) u(i, a) = uPrev(i, a) = 0.0;
    rho(i) = rhoPrev(i) = rho0;
    ++excluded_;
  }
}

template <int Dim>
double WcsphScheme<Dim>::timeStepLimit() const
{
  const double mine[2] = {largestAcceleration_, largestSpeed_};
  double all[2] = {0.0, 0.0};
  Teuchos::reduceAll(*particles_.comm(), Teuchos::REDUCE_MAX, 2, mine, all);
  const double h = kernel_.smoothingLength();
  const double force = all[0] > 0.0 ? std::sqrt(h / all[0]) : std::numeric_limits<double>::infinity();
  return settings_.cflNumber * std::min(force, h / (settings_.state.soundSpeed + all[1]));
}

template <int Dim>
SummaryEntries WcsphScheme<Dim>::summary() const
{
  return {{"particles excluded by density", static_cast<long>(excludedTotal())},
          {"sound speed", settings_.state.soundSpeed},
          {"density diffusion", settings_.densityDiffusion},
          {"artificial viscosity", settings_.artificialViscosity},
          {"acoustic cfl number", settings_.cflNumber}};
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(WcsphScheme)

}  // namespace nami
