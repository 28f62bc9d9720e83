#include "operators/ParticleShifting.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Teuchos_CommHelpers.hpp>

#include "core/ScratchArray.hpp"
#include "operators/ParticleVolume.hpp"

namespace nami {

namespace {
constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);
constexpr double tensileWeight = 0.2;  // R of Lind et al. (2012)

// (W / W(dx))^4, the exponent n = 4 of Lind et al. (2012).
double tensileTerm(double w, double inverseWdx)
{
  const double q = w * inverseWdx;
  const double q2 = q * q;
  return tensileWeight * q2 * q2;
}

}  // namespace

void accumulate(ShiftReport& totals, const ShiftReport& shift)
{
  totals.speed = std::max(totals.speed, shift.speed);
  totals.largest = std::max(totals.largest, shift.largest);
  totals.shifted += shift.shifted;
  totals.capped += shift.capped;
  totals.tangential += shift.tangential;
}

template <int Dim>
ShiftReport applyFickianShift(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop,
                              const FickianShiftParameters& parameters, double dt)
{
  const int n = particles.numOwned();
  const ParticleSet<Dim>& view = particles;
  const ConstFieldView kind = view.field(fields::kind);
  const ConstFieldView mass = view.field(fields::mass);
  const ConstFieldView rho = view.field(fields::density);
  const ConstFieldView u = view.field(fields::velocity);
  const ScratchArray volume = particleVolumes(view);
  const bool hasPressure = particles.hasField(fields::pressure);
  const ConstFieldView p = hasPressure ? view.field(fields::pressure) : ConstFieldView();
  const double h = loop.kernel().smoothingLength();
  const double inverseWdx = 1.0 / loop.kernel().value(parameters.spacing);
  const double maxShift = parameters.maxShiftRatio * parameters.spacing;
  const double inverseRho0 = 1.0 / parameters.referenceDensity;
  const double surfaceDensity = parameters.surfaceDensity;
  const bool marked = particles.hasField(fields::freeSurface);  // the detector's marks, else the density
  const ConstFieldView mark = marked ? view.field(fields::freeSurface) : ConstFieldView();
  // Whether each local particle is a surface particle (1) or not (0), once, rather than per pair.
  ScratchArray surface(static_cast<std::size_t>(particles.numLocal()));
  for (int j = 0; j < particles.numLocal(); ++j)
    surface[j] = (kind(j) == fluidKind && (marked ? mark(j) != 0.0 : rho(j) < surfaceDensity)) ? 1.0 : 0.0;

  // Per owned particle: the shift, and the velocity and pressure changes, all
  // from the fields before any particle moved; applied afterwards.
  ScratchArray shift(static_cast<std::size_t>(n) * Dim, 0.0);
  ScratchArray du(static_cast<std::size_t>(n) * Dim, 0.0);
  ScratchArray dp(hasPressure ? n : 0, 0.0);
  const auto speedOf = [&](int i) {
    double s2 = 0.0;
    for (int a = 0; a < Dim; ++a) s2 += u(i, a) * u(i, a);
    return std::sqrt(s2);
  };
  ShiftReport report;
  for (int i = 0; i < n; ++i)
    if (kind(i) == fluidKind && speedOf(i) > report.speed) report.speed = speedOf(i);  // NaN left out
  const bool fastest = parameters.speed == ShiftingSpeed::Fastest;
  if (fastest) {
    double global = 0.0;
    Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_MAX, report.speed, Teuchos::outArg(global));
    report.speed = global;
  }
  // A row's pairs, gathered by a small visitor and then summed in the row's
  // order: the sums below are those of one pass with everything in the visitor.
  struct RowPair {
    double rij[Dim];
    double r, F;
    int j;
  };
  std::vector<RowPair> row;
  const Kernel<Dim> kernel = loop.kernel();
  for (int i = 0; i < n; ++i) {
    if (kind(i) != fluidKind || surface[i] != 0.0) continue;
    const double diffusion = parameters.coefficient * h * (fastest ? report.speed : speedOf(i)) * dt;
    if (!(diffusion > 0.0)) continue;  // at rest (or not finite): nothing to shift

    row.clear();
    bool nearSurface = false;
    loop.forEachPair(i, [&](int j, const double* rij, double r, double F) {
      RowPair& q = row.emplace_back();
      for (int a = 0; a < Dim; ++a) q.rij[a] = rij[a];
      q.r = r;
      q.F = F;
      q.j = j;
      nearSurface |= surface[j] != 0.0;
    });
    if (nearSurface && parameters.nearSurface == NearSurfaceShift::None) continue;

    double gradC[Dim] = {};
    double outward[Dim] = {};    // towards the surface particles in the support
    double rawU[Dim][Dim] = {};  // sum_j V_j (u_j,a - u_i,a) grad_i W_ij,b
    double rawP[Dim] = {};       // sum_j V_j (p_j - p_i) grad_i W_ij
    for (const RowPair& q : row) {
      const int j = q.j;
      const double* rij = q.rij;
      const double F = q.F;
      const double W = kernel.value(q.r);
      const double vF = volume[j] * F;
      const double c = mass(j) * inverseRho0 * F * (1.0 + tensileTerm(W, inverseWdx));
      for (int a = 0; a < Dim; ++a) gradC[a] += c * rij[a];
      if (surface[j] != 0.0)
        for (int a = 0; a < Dim; ++a) outward[a] -= rij[a] * W;
      for (int a = 0; a < Dim; ++a) {
        const double d = u(j, a) - u(i, a);
        for (int b = 0; b < Dim; ++b) rawU[a][b] += vF * d * rij[b];
      }
      if (hasPressure) {
        const double d = p(j) - p(i);
        for (int b = 0; b < Dim; ++b) rawP[b] += vF * d * rij[b];
      }
    }

    double dr[Dim];
    for (int a = 0; a < Dim; ++a) dr[a] = -diffusion * gradC[a];
    if (nearSurface) {
      double norm2 = 0.0;
      for (int a = 0; a < Dim; ++a) norm2 += outward[a] * outward[a];
      if (!(norm2 > 0.0)) continue;
      double along = 0.0;
      for (int a = 0; a < Dim; ++a) along += dr[a] * outward[a];
      for (int a = 0; a < Dim; ++a) dr[a] -= along / norm2 * outward[a];
      ++report.tangential;
    }
    double length2 = 0.0;
    for (int a = 0; a < Dim; ++a) length2 += dr[a] * dr[a];
    if (!(length2 > 0.0)) continue;
    double length = std::sqrt(length2);
    if (length > maxShift) {
      for (int a = 0; a < Dim; ++a) dr[a] *= maxShift / length;
      length = maxShift;
      ++report.capped;
    }

    // dr . (grad phi)_i, the gradient the raw sum times the lattice normalisation.
    for (int a = 0; a < Dim; ++a) {
      double change = 0.0;
      for (int b = 0; b < Dim; ++b) change += rawU[a][b] * dr[b];
      du[i * Dim + a] = parameters.gradientScale * change;
    }
    if (hasPressure) {
      double change = 0.0;
      for (int b = 0; b < Dim; ++b) change += rawP[b] * dr[b];
      dp[i] = parameters.gradientScale * change;
    }
    for (int a = 0; a < Dim; ++a) shift[i * Dim + a] = dr[a];
    ++report.shifted;
    if (length > report.largest) report.largest = length;
  }

  const FieldView x = particles.field(fields::position);
  const FieldView velocity = particles.field(fields::velocity);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < Dim; ++a) {
      x(i, a) += shift[i * Dim + a];
      velocity(i, a) += du[i * Dim + a];
    }
  if (hasPressure) {
    const FieldView pressure = particles.field(fields::pressure);
    for (int i = 0; i < n; ++i) pressure(i) += dp[i];
  }
  return report;
}

template ShiftReport applyFickianShift<2>(ParticleSet<2>&, const NeighborLoop<2>&, const FickianShiftParameters&,
                                          double);
template ShiftReport applyFickianShift<3>(ParticleSet<3>&, const NeighborLoop<3>&, const FickianShiftParameters&,
                                          double);

}  // namespace nami
