#include "operators/SummationDensity.hpp"

#include <cmath>
#include <utility>

namespace nami {

namespace {
// The rows' sums for one kind of displacement (plain, or nearest image). A
// function of its own, with the views as arguments, so that the compiler
// keeps them in registers as in a plain loop.
template <int Dim, class Displacement>
void sumRows(const NeighborList<Dim>& list, ConstFieldView x, ConstFieldView m, FieldView rho, const double* onlyFluid,
             const Kernel<Dim>& kernel, Displacement displacement)
{
  const double w0 = kernel.value(0.0);
  const double support2 = kernel.support() * kernel.support();
  const double fluid = static_cast<double>(ParticleKind::Fluid);
  for (int i = 0; i < list.numRows(); ++i) {
    if (onlyFluid && onlyFluid[i] != fluid) continue;
    double xi[Dim];
    for (int a = 0; a < Dim; ++a) xi[a] = x(i, a);
    double sum = m(i) * w0;
    list.forEachNeighbor(i, [&](int j) {
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double d = displacement(a, xi[a] - x(j, a));
        r2 += d * d;
      }
      if (r2 < support2) sum += m(j) * kernel.value(std::sqrt(r2));
    });
    rho(i) = sum;
  }
}

template <int Dim>
void sumStoredRows(const PairGeometry<Dim>& pairs, ConstFieldView m, FieldView rho, const double* onlyFluid,
                   const Kernel<Dim>& kernel)
{
  const double w0 = kernel.value(0.0);
  const double fluid = static_cast<double>(ParticleKind::Fluid);
  for (int i = 0; i < pairs.numRows(); ++i) {
    if (onlyFluid && onlyFluid[i] != fluid) continue;
    double sum = m(i) * w0;
    pairs.forEachPair(i, [&](const auto& p) { sum += m(p.j) * kernel.value(p.r); });
    rho(i) = sum;
  }
}
}  // namespace

template <int Dim>
void computeSummationDensity(ParticleSet<Dim>& particles, const NeighborList<Dim>& list, const Kernel<Dim>& kernel,
                             DensityRows rows, const PairGeometry<Dim>* pairs)
{
  particles.addField(fields::density);
  const double* onlyFluid = rows == DensityRows::Fluid ? std::as_const(particles).field(fields::kind).data : nullptr;
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const ConstFieldView m = std::as_const(particles).field(fields::mass);
  const FieldView rho = particles.field(fields::density);
  // The stored rows serve the fluid rows, and every row where they hold every neighbour.
  if (pairs && pairs->current() && (onlyFluid || pairs->holdsEveryRow())) {
    sumStoredRows<Dim>(*pairs, m, rho, onlyFluid, kernel);
    return;
  }
  withDisplacement(list.box(),
                   [&](auto displacement) { sumRows<Dim>(list, x, m, rho, onlyFluid, kernel, displacement); });
}

template void computeSummationDensity<2>(ParticleSet<2>&, const NeighborList<2>&, const Kernel<2>&, DensityRows,
                                         const PairGeometry<2>*);
template void computeSummationDensity<3>(ParticleSet<3>&, const NeighborList<3>&, const Kernel<3>&, DensityRows,
                                         const PairGeometry<3>*);

}  // namespace nami
