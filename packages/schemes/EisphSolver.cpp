#include "schemes/EisphSolver.hpp"

#include <algorithm>

#include "schemes/BoundaryPressure.hpp"
#include "schemes/PressureLevel.hpp"

namespace nami {

template <int Dim>
PressureSolveStats EisphSolver<Dim>::solve(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain,
                                           const PressurePoisson<Dim>& rows, bool)
{
  const int n = rows.numRows();
  for (int sweep = 0; sweep < sweeps_; ++sweep) {
    const FieldView p = particles.field(fields::pressure);
    next_.resize(n);
    for (int i = 0; i < n; ++i) {
      switch (rows.row(i)) {
        case PressureRow::Fluid: {
          double sumA = 0.0, sumAP = 0.0;
          if (sweep == 0 && rows.hasPressureSums()) {
            sumA = rows.coefficientSum(i);
            sumAP = rows.pressureSum(i);
          } else {
            rows.forEachFluidCoefficient(i, [&](int j, double a) {
              sumA += a;
              sumAP += a * p(j);
            });
          }
          double value = sumA != 0.0 ? (rows.source(i) + sumAP) / sumA : 0.0;  // seed eq. (14)
          next_[i] = clampNegative_ ? std::max(value, 0.0) : value;
          break;
        }
        case PressureRow::Surface:
          next_[i] = 0.0;
          break;
        case PressureRow::Boundary:
          next_[i] = p(i);
          break;
      }
    }
    for (int i = 0; i < n; ++i) p(i) = next_[i];
    domain.updateGhosts({fields::pressure});
    if (rows.hasDirichletRows())
      applyBoundaryPressure(particles, domain, rows);
    else
      removeMeanPressure(particles);
  }
  return PressureSolveStats{sweeps_, 0.0};
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(EisphSolver)

}  // namespace nami
