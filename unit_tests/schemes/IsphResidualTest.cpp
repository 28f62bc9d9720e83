// The ISPH pressure satisfies its system (schemes/PressureMatrix.hpp) to the
// solver's tolerance: on a tank after 20 steps of ISPH, at 1, 2 and 3 ranks,
// the matrix and right-hand side PressureMatrix assembles from the rows and
// pressure before IsphSolver::solve, applied to the solved pressure, leave
// on the fluid rows a residual ||b - A x|| no larger than the tolerance
// times ||b - A x0||, x0 the initial guess (the previous pressure): what
// the default solver, Belos' CG, stops on ("Norm of Initial Residual"; so
// does GMRES with the right preconditioning ISPH uses). The fluid rows
// alone, because
// after the solve the wall and dummy pressures are extrapolated anew, and
// those enter no fluid row (their columns went to the right-hand side).
// The solve runs without the clamp of negative pressures, which would move
// the solution off the system.
#include <array>
#include <cmath>
#include <string>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_UnitTestHarness.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include "operators/PressurePoisson.hpp"
#include "schemes/IsphSolver.hpp"
#include "schemes/PressureMatrix.hpp"
#include "schemes/ProjectionStep.hpp"
#include "schemes/SchemesTestSupport.hpp"
#include "simulation/InputSchema.hpp"

namespace {
using namespace nami;
using namespace nami::testing;
using MV = Tpetra::MultiVector<double, LocalIndex, GlobalId>;

/// ||b - A x|| over the fluid rows, and ||b - A x|| and ||b|| over all rows, over all ranks.
std::array<double, 3> norms(const PressureMatrix<2>& system, const MV& x, const PressurePoisson<2>& rows)
{
  const auto& b = *system.rightHandSide();
  MV residual(b, Teuchos::Copy);
  system.matrix()->apply(x, residual, Teuchos::NO_TRANS, -1.0, 1.0);
  const auto r = residual.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto bv = b.getLocalViewHost(Tpetra::Access::ReadOnly);
  double sums[3] = {0.0, 0.0, 0.0}, all[3];
  for (int i = 0; i < rows.numRows(); ++i) {
    if (rows.row(i) == PressureRow::Fluid) sums[0] += r(i, 0) * r(i, 0);
    sums[1] += r(i, 0) * r(i, 0);
    sums[2] += bv(i, 0) * bv(i, 0);
  }
  Teuchos::reduceAll(*x.getMap()->getComm(), Teuchos::REDUCE_SUM, 3, sums, all);
  return {std::sqrt(all[0]), std::sqrt(all[1]), std::sqrt(all[2])};
}

TEUCHOS_UNIT_TEST(IsphSolution, SatisfiesItsRowsToTheTolerance)
{
  auto sim = tankAfterSteps("ISPH", 20, "isph_residual");
  auto& particles = sim->particles();
  auto& domain = sim->domain();
  const double dt = 1e-3;
  PressurePoisson<2> rows(testing::projectionStep(*sim).settings().poisson, sim->kernel());
  rows.prepare(particles, domain.neighbors(), dt);
  PressureMatrix<2> system;
  system.buildPattern(particles, domain.neighbors());
  system.assemble(particles, rows);
  const MV x0(particles.owned(fields::pressure), Teuchos::Copy);
  const auto initial = norms(system, x0, rows);

  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", std::string("ISPH"));
  validateRunInput(input);  // the default solver: CG, Chebyshev, tolerance 1e-8
  const auto& scheme = input.sublist("Scheme");
  const double tolerance = scheme.sublist("Linear Solver").get<double>("Convergence Tolerance");
  IsphSolver<2> solver(scheme.sublist("Linear Solver"), scheme.sublist("Preconditioner"), false);
  const PressureSolveStats stats = solver.solve(particles, domain, rows, true);

  const auto solved = norms(system, particles.owned(fields::pressure), rows);
  const double reached = solved[0] / initial[1];
  out << "fluid rows' ||b - A x|| " << solved[0] << " (all rows " << solved[1] << "), ||b - A x0|| " << initial[1]
      << ", ||b|| " << initial[2] << ": relative to the initial residual " << reached << ", to ||b|| "
      << solved[0] / initial[2] << "; Belos: " << stats.iterations << " iterations, achieved " << stats.residual
      << ", tolerance " << tolerance << "\n";
  TEST_COMPARE(stats.iterations, >, 1);
  TEST_COMPARE(initial[1], >, 0.0);
  // Belos' own measure and ours agree to rounding (1e-6 of the tolerance's size).
  TEST_COMPARE(reached, <=, tolerance * (1.0 + 1e-6));
}

}  // namespace
