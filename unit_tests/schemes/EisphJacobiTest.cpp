// One EISPH sweep (seed eq. 14, schemes/EisphSolver.hpp) is one Jacobi
// iteration of the matrix ISPH assembles (schemes/PressureMatrix.hpp) for
// the same rows, from the same pressure: x' = x + D^-1 (b - A x). On a tank
// after 20 steps of EISPH (free surface, walls, a nonzero pressure), at 1, 2
// and 3 ranks, for every fluid and surface row, to rounding; the sweep runs
// without the clamp of negative pressures, which is no part of eq. (14).
//
// Why to rounding: on a fluid row, d = -sum_j A_ij and
// b - A x = sum_j A_ij x_i - B_i - sum_j A_ij P_j (unknowns from x, the
// surface and wall neighbours from their known values), so
// x + (b - A x)/d = (B_i + sum_j A_ij P_j) / sum_j A_ij, eq. (14). The two
// differ by the rounding of sums of n terms: at most (n + 4) eps times
// (sum_j |A_ij P_j| + |B_i| + |sum_j A_ij x_i|) / |sum_j A_ij|.
#include <cmath>
#include <limits>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_UnitTestHarness.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include "operators/PressurePoisson.hpp"
#include "schemes/EisphSolver.hpp"
#include "schemes/PressureMatrix.hpp"
#include "schemes/ProjectionStep.hpp"
#include "schemes/SchemesTestSupport.hpp"

namespace {
using namespace nami;
using namespace nami::testing;

constexpr double eps = std::numeric_limits<double>::epsilon();

TEUCHOS_UNIT_TEST(EisphSweep, IsOneJacobiIterationOfTheIsphMatrix)
{
  auto sim = tankAfterSteps("EISPH", 20, "eisph_jacobi");
  auto& particles = sim->particles();
  auto& domain = sim->domain();
  const auto& comm = *particles.comm();
  const double dt = 1e-3;
  PressurePoisson<2> rows(testing::projectionStep(*sim).settings().poisson, sim->kernel());
  rows.prepare(particles, domain.neighbors(), dt, true);

  PressureMatrix<2> system;
  system.buildPattern(particles, domain.neighbors());
  system.assemble(particles, rows);
  const auto& A = *system.matrix();
  const auto& b = *system.rightHandSide();
  using MV = Tpetra::MultiVector<double, LocalIndex, GlobalId>;
  const MV x(particles.owned(fields::pressure), Teuchos::Copy);
  MV residual(b, Teuchos::Copy);
  A.apply(x, residual, Teuchos::NO_TRANS, -1.0, 1.0);  // b - A x
  Tpetra::Vector<double, LocalIndex, GlobalId> diagonal(A.getRowMap());
  A.getLocalDiagCopy(diagonal);
  std::vector<double> jacobi(rows.numRows()), bound(rows.numRows(), 0.0);
  {
    const auto xv = x.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto rv = residual.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto dv = diagonal.getLocalViewHost(Tpetra::Access::ReadOnly);
    const ConstFieldView p = std::as_const(particles).field(fields::pressure);
    for (int i = 0; i < rows.numRows(); ++i) {
      jacobi[i] = xv(i, 0) + rv(i, 0) / dv(i, 0);
      if (rows.row(i) != PressureRow::Fluid) continue;
      double magnitude = std::abs(rows.source(i)), sumA = 0.0;
      int terms = 0;
      rows.forEachFluidCoefficient(i, [&](int j, double a) {
        magnitude += std::abs(a * p(j));
        sumA += a;
        ++terms;
      });
      magnitude += std::abs(sumA * p(i));
      bound[i] = (terms + 4) * eps * magnitude / std::abs(sumA);
    }
  }

  EisphSolver<2>(1, false).solve(particles, domain, rows, true);

  const ConstFieldView p = std::as_const(particles).field(fields::pressure);
  double worst = 0.0, beyondRounding = 0.0, largest = 0.0;
  int fluid = 0, surface = 0, surfaceDiffer = 0;
  for (int i = 0; i < rows.numRows(); ++i) {
    if (rows.row(i) == PressureRow::Fluid) {
      ++fluid;
      worst = std::max(worst, std::abs(p(i) - jacobi[i]));
      beyondRounding = std::max(beyondRounding, std::abs(p(i) - jacobi[i]) / bound[i]);
      largest = std::max(largest, std::abs(p(i)));
    } else if (rows.row(i) == PressureRow::Surface) {
      ++surface;
      surfaceDiffer += p(i) != 0.0 || jacobi[i] != 0.0;
    }
  }
  double all[3] = {0.0, 0.0, 0.0}, mine[3] = {worst, beyondRounding, largest};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 3, mine, all);
  int counts[3] = {fluid, surface, surfaceDiffer}, countsAll[3];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 3, counts, countsAll);
  out << countsAll[0] << " fluid rows, " << countsAll[1] << " surface rows: largest |EISPH - Jacobi| " << all[0]
      << " Pa (pressures up to " << all[2] << " Pa), largest / rounding bound " << all[1] << "; surface rows not 0 in "
      << countsAll[2] << "\n";
  TEST_COMPARE(countsAll[0], >, 300);
  TEST_COMPARE(countsAll[1], >, 20);
  TEST_COMPARE(all[2], >, 100.0);  // a pressure to compare
  TEST_COMPARE(all[1], <=, 1.0);
  TEST_EQUALITY_CONST(countsAll[2], 0);
}

}  // namespace
