#include "operators/PressureGradient.hpp"

#include <vector>

#include "operators/KernelCorrection.hpp"
#include "operators/ParticleVolume.hpp"

namespace nami {

namespace {
template <int Dim>
void applyCorrectedPressureCorrection(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, double dt)
{
  const int n = particles.numOwned();
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const ConstFieldView rho = std::as_const(particles).field(fields::density);
  const ConstFieldView p = std::as_const(particles).field(fields::pressure);
  const ConstFieldView tensor = std::as_const(particles).field(fields::gradientCorrection);
  const ScratchArray volume = particleVolumes(std::as_const(particles));
  const FieldView u = particles.field(fields::velocity);
  const double fluid = static_cast<double>(ParticleKind::Fluid);
  for (int i = 0; i < n; ++i) {
    if (kind(i) != fluid) continue;
    double sum[Dim] = {};
    loop.forEachPair(i, [&](int j, const double* rij, double, double F) {
      const double c = volume[j] * (p(j) - p(i)) * F;
      for (int a = 0; a < Dim; ++a) sum[a] += c * rij[a];
    });
    double L[symmetricComponents<Dim>], grad[Dim];
    loadPacked<Dim>(tensor, i, L);
    multiplyPacked<Dim>(L, sum, grad);
    for (int a = 0; a < Dim; ++a) u(i, a) -= dt * grad[a] / rho(i);
  }
}
}  // namespace

template <int Dim>
void applyPressureCorrection(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, double dt, double scale,
                             bool corrected)
{
  if (corrected) {
    applyCorrectedPressureCorrection(particles, loop, dt);
    return;
  }
  const int n = particles.numOwned();
  const ConstFieldView kind = particles.field(fields::kind);
  const ConstFieldView mass = particles.field(fields::mass);
  const ConstFieldView rho = particles.field(fields::density);
  const ConstFieldView p = particles.field(fields::pressure);
  const FieldView u = particles.field(fields::velocity);
  const double fluid = static_cast<double>(ParticleKind::Fluid);
  // P_j / rho_j^2 of every local particle, once, rather than a division per pair.
  ScratchArray q(static_cast<std::size_t>(particles.numLocal()));
  for (int j = 0; j < particles.numLocal(); ++j) q[j] = p(j) / (rho(j) * rho(j));
  for (int i = 0; i < n; ++i) {
    if (kind(i) != fluid) continue;
    const double qi = q[i];
    double grad[Dim] = {};
    loop.forEachPair(i, [&](int j, const double* rij, double, double F) {
      const double c = mass(j) * (qi + q[j]) * F;
      for (int a = 0; a < Dim; ++a) grad[a] += c * rij[a];
    });
    for (int a = 0; a < Dim; ++a) u(i, a) -= dt * scale * grad[a];  // seed eq. (6)-(7)
  }
}

template void applyPressureCorrection<2>(ParticleSet<2>&, const NeighborLoop<2>&, double, double, bool);
template void applyPressureCorrection<3>(ParticleSet<3>&, const NeighborLoop<3>&, double, double, bool);

}  // namespace nami
