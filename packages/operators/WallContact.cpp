#include "operators/WallContact.hpp"

#include <algorithm>
#include <cmath>

namespace nami {

template <int Dim>
long applyWallContact(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, const WallContactSettings& settings)
{
  if (settings.distance <= 0.0) return 0;
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const FieldView u = particles.field(fields::velocity);
  const double fluid = static_cast<double>(ParticleKind::Fluid);
  // An open boundary's buffer is not a wall: fluid must cross into it.
  const bool buffers = particles.hasField(fields::openBoundary);
  const ConstFieldView buffer = buffers ? std::as_const(particles).field(fields::openBoundary) : ConstFieldView{};
  const auto isWall = [&](int j) { return kind(j) != fluid && (!buffers || buffer(j) == 0.0); };
  long changed = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != fluid) continue;
    double normal[Dim] = {}, wallVelocity[Dim] = {};
    double weight = 0.0, nearest = settings.distance;
    loop.forEachValueAmong(i, isWall, [&](int j, const double* rij, double r, double W) {
      nearest = std::min(nearest, r);
      weight += W;
      for (int a = 0; a < Dim; ++a) {
        normal[a] += rij[a] * W;
        wallVelocity[a] += u(j, a) * W;
      }
    });
    if (nearest >= settings.distance || weight <= 0.0) continue;
    double length = 0.0;
    for (int a = 0; a < Dim; ++a) length += normal[a] * normal[a];
    length = std::sqrt(length);
    if (!(length > 0.0)) continue;
    double w = 0.0;
    for (int a = 0; a < Dim; ++a) w += (u(i, a) - wallVelocity[a] / weight) * normal[a] / length;
    if (w >= 0.0) continue;
    for (int a = 0; a < Dim; ++a) u(i, a) -= (1.0 + settings.restitution) * w * normal[a] / length;
    ++changed;
  }
  return changed;
}

template long applyWallContact<2>(ParticleSet<2>&, const NeighborLoop<2>&, const WallContactSettings&);
template long applyWallContact<3>(ParticleSet<3>&, const NeighborLoop<3>&, const WallContactSettings&);

}  // namespace nami
