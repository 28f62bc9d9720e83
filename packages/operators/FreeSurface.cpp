#include "operators/FreeSurface.hpp"

namespace nami {

namespace {
template <int Dim>
double divergenceAt(const NeighborLoop<Dim>& loop, ConstFieldView mass, int i, double factor)
{
  double sum = 0.0;
  loop.forEachPair(i, [&](int j, const double*, double r, double F) { sum -= mass(j) * r * r * F; });
  return factor * sum;  // factor = s / rho0
}
}  // namespace

template <int Dim>
double positionDivergence(const ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, int i, double scale,
                          double referenceDensity)
{
  return divergenceAt(loop, particles.field(fields::mass), i, scale / referenceDensity);
}

template <int Dim>
long markFreeSurface(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, double ratio, double scale,
                     double referenceDensity)
{
  particles.addField(fields::freeSurface);
  const ConstFieldView mass = std::as_const(particles).field(fields::mass);
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const ConstFieldView rho = std::as_const(particles).field(fields::density);
  const FieldView surface = particles.field(fields::freeSurface);
  const double fluid = static_cast<double>(ParticleKind::Fluid);
  const double threshold = ratio * Dim, factor = scale / referenceDensity;
  long marked = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    const bool on = kind(i) == fluid && rho(i) < referenceDensity && divergenceAt(loop, mass, i, factor) < threshold;
    surface(i) = on ? 1.0 : 0.0;
    marked += on;
  }
  return marked;
}

template double positionDivergence<2>(const ParticleSet<2>&, const NeighborLoop<2>&, int, double, double);
template double positionDivergence<3>(const ParticleSet<3>&, const NeighborLoop<3>&, int, double, double);
template long markFreeSurface<2>(ParticleSet<2>&, const NeighborLoop<2>&, double, double, double);
template long markFreeSurface<3>(ParticleSet<3>&, const NeighborLoop<3>&, double, double, double);

}  // namespace nami
