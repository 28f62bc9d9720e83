#include "operators/Viscosity.hpp"

#include <algorithm>

#include "operators/KernelCorrection.hpp"
#include "operators/ParticleVolume.hpp"

namespace nami {

namespace {
constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);

template <int Dim>
void addChange(FieldView u, const ScratchArray& change, int n)
{
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < Dim; ++a) u(i, a) += change[i * Dim + a];
}
}  // namespace

template <int Dim>
void addViscousVelocityChange(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, double nu, double eta2,
                              double dt, bool correctedLaplacian)
{
  const LaplacianPairWeight<Dim> weight(std::as_const(particles), correctedLaplacian);
  const int n = particles.numOwned();
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const ScratchArray volume = particleVolumes(std::as_const(particles));
  const double* V = volume.data();
  const FieldView u = particles.field(fields::velocity);
  ScratchArray change(static_cast<std::size_t>(n) * Dim, 0.0);
  for (int i = 0; i < n; ++i) {
    if (kind(i) != fluidKind) continue;
    double sum[Dim] = {};
    loop.forEachPair(i, [&](int j, const double* rij, double r, double F) {
      const double r2 = r * r;
      const double c = V[j] * 2.0 * nu * F * weight(i, j, rij, r2) / (r2 + eta2);
      for (int a = 0; a < Dim; ++a) sum[a] += c * (u(i, a) - u(j, a));
    });
    for (int a = 0; a < Dim; ++a) change[i * Dim + a] = dt * sum[a];
  }
  addChange<Dim>(u, change, n);
}

template <int Dim>
double addTurbulentViscousVelocityChange(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, double nu,
                                         double eta2, double dt, const SmagorinskyModel& model, bool correctedLaplacian)
{
  const LaplacianPairWeight<Dim> weight(std::as_const(particles), correctedLaplacian);
  const int n = particles.numOwned();
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const ScratchArray volume = particleVolumes(std::as_const(particles));
  const double* V = volume.data();
  const FieldView u = particles.field(fields::velocity);
  const FieldView nuT = particles.field(fields::eddyViscosity);
  ScratchArray change(static_cast<std::size_t>(n) * Dim, 0.0);
  ScratchArray next(static_cast<std::size_t>(n), 0.0);
  double largest = 0.0;
  for (int i = 0; i < n; ++i) {
    if (kind(i) != fluidKind) continue;
    double sum[Dim] = {};
    double grad[Dim][Dim] = {};  // the strain rate's unscaled SPH gradient, EddyViscosity.hpp
    loop.forEachPair(i, [&](int j, const double* rij, double r, double F) {
      const double r2 = r * r;
      const double pairNu = 2.0 * nu + nuT(i) + (kind(j) == fluidKind ? nuT(j) : nuT(i));
      const double vF = V[j] * F;
      const double c = vF * pairNu * weight(i, j, rij, r2) / (r2 + eta2);
      for (int a = 0; a < Dim; ++a) {
        const double du = u(i, a) - u(j, a);
        sum[a] += c * du;
        for (int b = 0; b < Dim; ++b) grad[a][b] -= vF * du * rij[b];
      }
    });
    for (int a = 0; a < Dim; ++a) change[i * Dim + a] = dt * sum[a];
    next[i] = smagorinskyViscosity<Dim>(grad, model);
    largest = std::max(largest, next[i]);
  }
  addChange<Dim>(u, change, n);
  for (int i = 0; i < n; ++i) nuT(i) = next[i];
  return largest;
}

template void addViscousVelocityChange<2>(ParticleSet<2>&, const NeighborLoop<2>&, double, double, double, bool);
template void addViscousVelocityChange<3>(ParticleSet<3>&, const NeighborLoop<3>&, double, double, double, bool);
template double addTurbulentViscousVelocityChange<2>(ParticleSet<2>&, const NeighborLoop<2>&, double, double, double,
                                                     const SmagorinskyModel&, bool);
template double addTurbulentViscousVelocityChange<3>(ParticleSet<3>&, const NeighborLoop<3>&, double, double, double,
                                                     const SmagorinskyModel&, bool);

}  // namespace nami
