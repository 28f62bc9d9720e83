#include "schemes/BoundaryPressure.hpp"

namespace nami {

template <int Dim>
void applyBoundaryPressure(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain, const PressurePoisson<Dim>& rows)
{
  const FieldView p = particles.field(fields::pressure);
  for (int b = 0; b < rows.numRows(); ++b) {
    if (rows.row(b) != PressureRow::Boundary) continue;
    double value = rows.source(b);
    rows.forEachBoundaryWeight(b, [&](int f, double w) { value += w * p(f); });
    p(b) = value;
  }
  domain.updateGhosts({fields::pressure});
}

template void applyBoundaryPressure<2>(ParticleSet<2>&, ParticleDomain<2>&, const PressurePoisson<2>&);
template void applyBoundaryPressure<3>(ParticleSet<3>&, ParticleDomain<3>&, const PressurePoisson<3>&);

}  // namespace nami
