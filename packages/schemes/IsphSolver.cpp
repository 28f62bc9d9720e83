#include "schemes/IsphSolver.hpp"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include "input/InputValidation.hpp"
#include "schemes/EisphSolver.hpp"

namespace nami {

template <int Dim>
struct IsphSolver<Dim>::Trilinos {
  using Map = typename ParticleSet<Dim>::Map;
  using MV = typename ParticleSet<Dim>::MultiVector;
  using Matrix = Tpetra::CrsMatrix<double, LocalIndex, GlobalId>;
  using Operator = Tpetra::Operator<double, LocalIndex, GlobalId>;
  using RowMatrix = Tpetra::RowMatrix<double, LocalIndex, GlobalId>;
  using Preconditioner = Ifpack2::Preconditioner<double, LocalIndex, GlobalId>;
  using Problem = Belos::LinearProblem<double, MV, Operator>;
  using Solver = Belos::SolverManager<double, MV, Operator>;

  std::string solverType;
  Teuchos::RCP<Teuchos::ParameterList> solverParameters;
  std::string preconditionerType;
  Teuchos::ParameterList preconditionerParameters;

  Teuchos::RCP<Matrix> matrix;
  Teuchos::RCP<MV> rhs;
  Teuchos::RCP<Preconditioner> preconditioner;
  Teuchos::RCP<Solver> solver;
  std::vector<LocalIndex> columns;
  std::vector<double> values;
};

namespace {
// Splits off our "Type" key; everything else is Trilinos' own.
std::string takeType(const Teuchos::ParameterList& in, Teuchos::ParameterList& out, const std::string& fallback)
{
  out = in;
  std::string type = fallback;
  if (out.isParameter("Type")) {
    type = out.get<std::string>("Type");
    out.remove("Type");
  }
  return type;
}
}  // namespace

template <int Dim>
IsphSolver<Dim>::IsphSolver(const Teuchos::ParameterList& linearSolver, const Teuchos::ParameterList& preconditioner,
                            bool clampNegative)
    : t_(std::make_unique<Trilinos>()), clampNegative_(clampNegative)
{
  t_->solverParameters = Teuchos::rcp(new Teuchos::ParameterList);
  t_->solverType = takeType(linearSolver, *t_->solverParameters, "GMRES");
  t_->preconditionerType = takeType(preconditioner, t_->preconditionerParameters, "RILUK");
  Belos::SolverFactory<double, typename Trilinos::MV, typename Trilinos::Operator> factory;
  if (!factory.isSupported(t_->solverType)) {
    std::string accepted;
    for (const auto& name : factory.supportedSolverNames()) accepted += (accepted.empty() ? "'" : ", '") + name + "'";
    throw InputError("parameter 'Nami/Scheme/Linear Solver/Type' = '" + t_->solverType +
                     "' is not a Belos solver; accepted: " + accepted);
  }
  try {
    t_->solver = factory.create(t_->solverType, t_->solverParameters);
  } catch (const std::exception& e) {
    throw InputError("sublist 'Nami/Scheme/Linear Solver' rejected by Belos: " + std::string(e.what()));
  }
}

template <int Dim>
IsphSolver<Dim>::~IsphSolver() = default;

template <int Dim>
std::size_t IsphSolver<Dim>::bytes() const
{
  if (t_->matrix.is_null()) return 0;
  const std::size_t entries = t_->matrix->getNodeNumEntries(), rows = t_->matrix->getNodeNumRows();
  // values + column indices + row offsets, the right-hand side, and the
  // preconditioner's factors (ILU(0)-sized).
  return entries * (2 * sizeof(double) + 2 * sizeof(LocalIndex)) + rows * (2 * sizeof(std::size_t) + sizeof(double));
}

template <int Dim>
PressureSolveStats IsphSolver<Dim>::solve(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain,
                                          const PressurePoisson<Dim>& rows, bool patternChanged)
{
  using Matrix = typename Trilinos::Matrix;
  const auto& list = domain.neighbors();
  const int n = rows.numRows();
  Trilinos& t = *t_;
  const bool newPattern = patternChanged || t.matrix.is_null();
  if (newPattern) {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: graph + symbolic set-up"));
    // One entry per neighbour-list pair plus the diagonal; columns are local
    // indices of the overlap map (owned, then ghosts).
    Teuchos::Array<std::size_t> perRow(n);
    for (int i = 0; i < n; ++i) perRow[i] = list.count(i) + 1;
    t.matrix = Teuchos::rcp(new Matrix(particles.ownedMap(), particles.overlapMap(), perRow()));
    for (int i = 0; i < n; ++i) {
      t.columns.assign(1, i);
      list.forEachNeighbor(i, [&](int j) { t.columns.push_back(j); });
      t.values.assign(t.columns.size(), 0.0);
      t.matrix->insertLocalValues(i, t.columns.size(), t.values.data(), t.columns.data());
    }
    t.matrix->fillComplete(particles.ownedMap(), particles.ownedMap());
    t.rhs = Teuchos::rcp(new typename Trilinos::MV(particles.ownedMap(), 1));
    t.preconditioner = Teuchos::null;
    if (t.preconditionerType != "None") {
      Ifpack2::Factory factory;
      t.preconditioner = factory.create<typename Trilinos::RowMatrix>(t.preconditionerType, t.matrix);
      t.preconditioner->setParameters(t.preconditionerParameters);
      t.preconditioner->initialize();
    }
  }

  {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: assemble"));
    // Entries outside the support this step stay in the pattern with value 0.
    // Fluid rows are negated so that the diagonal is positive:
    //   -sum_j A_ij P_i + sum_j A_ij P_j = -B_i.
    t.matrix->resumeFill();
    t.matrix->setAllToScalar(0.0);
    auto rhs = t.rhs->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (int i = 0; i < n; ++i) {
      t.columns.assign(1, i);
      t.values.assign(1, 1.0);
      double b = 0.0;
      switch (rows.row(i)) {
        case PressureRow::Fluid: {
          double sumA = 0.0;
          rows.forEachFluidCoefficient(i, [&](int j, double a) {
            t.columns.push_back(j);
            t.values.push_back(a);
            sumA += a;
          });
          if (sumA != 0.0) {
            t.values[0] = -sumA;
            b = -rows.source(i);
          } else {
            t.columns.resize(1);
            t.values.resize(1);
          }
          break;
        }
        case PressureRow::Surface: break;
        case PressureRow::Boundary:
          rows.forEachBoundaryWeight(i, [&](int f, double w) {
            t.columns.push_back(f);
            t.values.push_back(-w);
          });
          b = rows.source(i);
          break;
      }
      rhs(i, 0) = b;
      t.matrix->replaceLocalValues(i, static_cast<LocalIndex>(t.columns.size()), t.values.data(), t.columns.data());
    }
    t.matrix->fillComplete(particles.ownedMap(), particles.ownedMap());
    if (!t.preconditioner.is_null()) t.preconditioner->compute();
  }

  PressureSolveStats stats;
  {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: Krylov solve"));
    // The previous pressure is the initial guess; the solution lands in the
    // owned rows of the pressure field itself.
    auto solution = Teuchos::rcpFromRef(particles.owned(fields::pressure));
    auto problem = Teuchos::rcp(new typename Trilinos::Problem(t.matrix, solution, t.rhs));
    if (!t.preconditioner.is_null()) problem->setRightPrec(t.preconditioner);
    problem->setProblem();
    t.solver->setProblem(problem);
    const Belos::ReturnType result = t.solver->solve();
    stats.iterations = t.solver->getNumIters();
    stats.residual = t.solver->achievedTol();
    if (result != Belos::Converged && particles.comm()->getRank() == 0)
      std::cerr << "nami: warning: ISPH pressure solve did not converge (" << stats.iterations
                << " iterations, relative residual " << stats.residual << ")\n";
  }
  if (clampNegative_) {
    const FieldView p = particles.field(fields::pressure);
    for (int i = 0; i < n; ++i)
      if (rows.row(i) == PressureRow::Fluid) p(i) = std::max(p(i), 0.0);
  }
  domain.updateGhosts({fields::pressure});
  if (clampNegative_) applyBoundaryPressure(particles, domain, rows);
  return stats;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(IsphSolver)

}  // namespace nami
