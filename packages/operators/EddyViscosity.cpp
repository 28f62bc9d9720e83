#include "operators/EddyViscosity.hpp"

#include <algorithm>
#include <cmath>

#include "operators/ParticleVolume.hpp"

namespace nami {

template <int Dim>
double computeSmagorinskyViscosity(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop,
                                   const SmagorinskyModel& model)
{
  const int n = particles.numOwned();
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const ScratchArray volume = particleVolumes(std::as_const(particles));
  const ConstFieldView u = std::as_const(particles).field(fields::velocity);
  const FieldView nuT = particles.field(fields::eddyViscosity);
  const double fluid = static_cast<double>(ParticleKind::Fluid);
  double largest = 0.0;
  for (int i = 0; i < n; ++i) {
    if (kind(i) != fluid) {
      nuT(i) = 0.0;
      continue;
    }
    double grad[Dim][Dim] = {};  // grad[a][b] = d u_a / d x_b, unscaled
    loop.forEachPair(i, [&](int j, const double* rij, double, double F) {
      const double v = volume[j] * F;
      for (int a = 0; a < Dim; ++a) {
        const double du = u(j, a) - u(i, a);
        for (int b = 0; b < Dim; ++b) grad[a][b] += v * du * rij[b];
      }
    });
    nuT(i) = smagorinskyViscosity<Dim>(grad, model);
    largest = std::max(largest, nuT(i));
  }
  return largest;
}

template double computeSmagorinskyViscosity<2>(ParticleSet<2>&, const NeighborLoop<2>&, const SmagorinskyModel&);
template double computeSmagorinskyViscosity<3>(ParticleSet<3>&, const NeighborLoop<3>&, const SmagorinskyModel&);

}  // namespace nami
