#include "operators/SpongeLayer.hpp"

#include <algorithm>
#include <utility>

#include "core/ParticleSet.hpp"

namespace nami {

double SpongeZone::damping(double coordinate) const
{
  const double s = std::clamp((coordinate - start) / (end - start), 0.0, 1.0);
  return strength * s * s;
}

template <int Dim>
void applySponge(ParticleSet<Dim>& particles, const SpongeZone& zone, double dt)
{
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const FieldView u = particles.field(fields::velocity);
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != static_cast<double>(ParticleKind::Fluid)) continue;
    const double factor = 1.0 / (1.0 + dt * zone.damping(x(i, zone.axis)));
    for (int a = 0; a < Dim; ++a) u(i, a) *= factor;
  }
}

template void applySponge<2>(ParticleSet<2>&, const SpongeZone&, double);
template void applySponge<3>(ParticleSet<3>&, const SpongeZone&, double);

}  // namespace nami
