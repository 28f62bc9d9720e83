#include "schemes/IsphSolver.hpp"

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <utility>

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include "core/TpetraCompat.hpp"
#include "input/InputValidation.hpp"
#include "schemes/BoundaryPressure.hpp"
#include "schemes/PressureLevel.hpp"
#include "schemes/PressureMatrix.hpp"

namespace nami {

namespace {
using Matrix = Tpetra::CrsMatrix<double, LocalIndex, GlobalId>;
using Operator = Tpetra::Operator<double, LocalIndex, GlobalId>;
using MV = Tpetra::MultiVector<double, LocalIndex, GlobalId>;

/// A preconditioner whose set-up follows the matrix: symbolic (the pattern)
/// after each neighbour rebuild, numeric (the values) every step.
class Preconditioner {
 public:
  virtual ~Preconditioner() = default;
  virtual void patternChanged(const Teuchos::RCP<Matrix>& matrix) = 0;
  virtual void valuesChanged() = 0;
  virtual Teuchos::RCP<Operator> op() const = 0;
  /// Drops the set-up and the matrix it holds; patternChanged() comes next.
  virtual void release() = 0;
  /// Bytes beyond the matrix (factors, coarse levels, work vectors); estimated.
  virtual std::size_t bytes(std::size_t matrixBytes, std::size_t rows) const = 0;
};

class Ifpack2Preconditioner : public Preconditioner {
 public:
  Ifpack2Preconditioner(std::string type, const Teuchos::ParameterList& parameters)
      : type_(std::move(type)), parameters_(parameters)
  {
    // The spectrum of the Jacobi-scaled matrix lies in [0, 2] (Gershgorin):
    // the true bound keeps Chebyshev positive definite, an estimate may not.
    if (type_ == "CHEBYSHEV" && !parameters_.isParameter("chebyshev: max eigenvalue"))
      parameters_.set("chebyshev: max eigenvalue", 2.0);
  }
  void patternChanged(const Teuchos::RCP<Matrix>& matrix) override
  {
    Ifpack2::Factory factory;
    prec_ = factory.create<Tpetra::RowMatrix<double, LocalIndex, GlobalId>>(type_, matrix);
    prec_->setParameters(parameters_);
    prec_->initialize();
  }
  void valuesChanged() override { prec_->compute(); }
  Teuchos::RCP<Operator> op() const override { return prec_; }
  void release() override { prec_ = Teuchos::null; }
  std::size_t bytes(std::size_t matrixBytes, std::size_t rows) const override
  {
    // Incomplete factorisations hold factors about the matrix's size; the
    // relaxations and Chebyshev a diagonal and a few vectors.
    const bool factors = type_ == "RILUK" || type_ == "ILUT" || type_ == "SCHWARZ";
    return (factors ? matrixBytes : 0) + 4 * rows * sizeof(double);
  }

 private:
  std::string type_;
  Teuchos::ParameterList parameters_;
  Teuchos::RCP<Ifpack2::Preconditioner<double, LocalIndex, GlobalId>> prec_;
};

/// Algebraic multigrid (MueLu). After a rebuild the hierarchy is set up from
/// scratch; on the other steps it is set up again for the new values, reusing
/// what the MueLu list's "reuse: type" allows (default "none": everything is
/// recomputed; "RP" fails in Trilinos 13.2 on this matrix, whose coarse
/// pattern does not stay inside the first set-up's static graph).
class MueLuPreconditioner : public Preconditioner {
 public:
  explicit MueLuPreconditioner(const Teuchos::ParameterList& parameters) : parameters_(parameters) {}
  void patternChanged(const Teuchos::RCP<Matrix>& matrix) override
  {
    matrix_ = matrix;
    prec_ = Teuchos::null;
  }
  void valuesChanged() override
  {
    if (prec_.is_null()) {
      Teuchos::ParameterList copy(parameters_);
      prec_ = MueLu::CreateTpetraPreconditioner(Teuchos::rcp_implicit_cast<Operator>(matrix_), copy);
    } else {
      MueLu::ReuseTpetraPreconditioner(matrix_, *prec_);
    }
  }
  Teuchos::RCP<Operator> op() const override { return prec_; }
  void release() override
  {
    prec_ = Teuchos::null;
    matrix_ = Teuchos::null;
  }
  std::size_t bytes(std::size_t matrixBytes, std::size_t rows) const override
  {
    // The coarse matrices (operator complexity - 1 times the fine one), the
    // transfer operators (about one entry per fine row each) and the
    // smoothers' vectors on the fine level.
    double complexity = 1.0;
    if (!prec_.is_null()) complexity = prec_->GetHierarchy()->GetOperatorComplexity();
    return static_cast<std::size_t>((complexity - 1.0) * static_cast<double>(matrixBytes)) +
           rows * (2 * (sizeof(double) + sizeof(LocalIndex)) + 4 * sizeof(double));
  }

 private:
  Teuchos::ParameterList parameters_;
  Teuchos::RCP<Matrix> matrix_;
  Teuchos::RCP<MueLu::TpetraOperator<double, LocalIndex, GlobalId>> prec_;
};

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

std::unique_ptr<Preconditioner> makePreconditioner(const Teuchos::ParameterList& list)
{
  Teuchos::ParameterList parameters;
  const std::string type = takeType(list, parameters, "CHEBYSHEV");
  const Teuchos::ParameterList muelu =
      parameters.isSublist("MueLu") ? parameters.sublist("MueLu") : defaultMueLuParameters();
  if (parameters.isSublist("MueLu")) parameters.remove("MueLu");
  if (type == "None") return nullptr;
  if (type == "MueLu") return std::make_unique<MueLuPreconditioner>(muelu);
  if (!Ifpack2::Factory::isSupported<Tpetra::RowMatrix<double, LocalIndex, GlobalId>>(type))
    throw InputError("parameter 'Nami/Scheme/Preconditioner/Type' = '" + type +
                     "' is neither an Ifpack2 preconditioner nor 'MueLu' or 'None'; accepted: 'None', 'MueLu', "
                     "'RELAXATION', 'CHEBYSHEV', 'RILUK', 'ILUT', 'SCHWARZ' and the other Ifpack2 names");
  return std::make_unique<Ifpack2Preconditioner>(type, parameters);
}
}  // namespace

Teuchos::ParameterList defaultMueLuParameters()
{
  Teuchos::ParameterList muelu;
  muelu.set("verbosity", std::string("none"));
  muelu.set("multigrid algorithm", std::string("unsmoothed"));
  muelu.set("smoother: type", std::string("CHEBYSHEV"));
  muelu.sublist("smoother: params").set("chebyshev: degree", 2);
  muelu.sublist("smoother: params").set("chebyshev: max eigenvalue", 2.0);
  return muelu;
}

template <int Dim>
struct IsphSolver<Dim>::Trilinos {
  using Problem = Belos::LinearProblem<double, MV, Operator>;
  using Solver = Belos::SolverManager<double, MV, Operator>;

  std::string solverType;
  Teuchos::RCP<Teuchos::ParameterList> solverParameters;
  PressureMatrix<Dim> system;
  std::unique_ptr<Preconditioner> preconditioner;
  Teuchos::RCP<Solver> solver;
};

template <int Dim>
IsphSolver<Dim>::IsphSolver(const Teuchos::ParameterList& linearSolver, const Teuchos::ParameterList& preconditioner,
                            bool clampNegative)
    : t_(std::make_unique<Trilinos>()), clampNegative_(clampNegative)
{
  t_->solverParameters = Teuchos::rcp(new Teuchos::ParameterList);
  t_->solverType = takeType(linearSolver, *t_->solverParameters, "CG");
  Belos::SolverFactory<double, MV, Operator> factory;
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
  t_->preconditioner = makePreconditioner(preconditioner);
}

template <int Dim>
IsphSolver<Dim>::~IsphSolver() = default;

template <int Dim>
void IsphSolver<Dim>::releaseForRebuild()
{
  // The matrix, the preconditioner's set-up and the solver's linear problem
  // (which holds both) are made again for the new rows after the rebuild; a
  // fresh solver manager is the one way to make Belos let go of its problem.
  Trilinos& t = *t_;
  t.system.release();
  if (t.preconditioner) t.preconditioner->release();
  Belos::SolverFactory<double, MV, Operator> factory;
  t.solver = factory.create(t.solverType, t.solverParameters);
}

template <int Dim>
std::size_t IsphSolver<Dim>::bytes() const
{
  const Trilinos& t = *t_;
  if (!t.system.hasPattern()) return 0;
  const std::size_t rows = tpetra::localNumRows(*t.system.matrix());
  const std::size_t matrix = t.system.bytes();
  // The Krylov vectors: GMRES keeps its basis of "Num Blocks" + 1 vectors and
  // a few more, CG and the other short-recurrence methods about five.
  std::size_t krylov = 5;
  const std::string& type = t.solverType;
  if (type.find("GMRES") != std::string::npos || type.find("Gmres") != std::string::npos) {
    const auto current = t.solver->getCurrentParameters();
    const int blocks = current->isParameter("Num Blocks") ? current->template get<int>("Num Blocks") : 300;
    krylov = static_cast<std::size_t>(blocks) + 4;
  }
  const std::size_t preconditioner = t.preconditioner ? t.preconditioner->bytes(matrix, rows) : 0;
  // The matrix's apply() keeps a vector on its column map (owned and ghost
  // rows) for the imported input, from the first product on, and every
  // vector the product is applied to keeps a send buffer of its halo rows
  // (about as many as the ghosts): the Krylov vectors and about four of the
  // preconditioner's.
  const std::size_t columns = tpetra::localNumElements(*t.system.matrix()->getColMap());
  const std::size_t ghosts = columns - rows;
  const std::size_t halo = columns + (krylov + 4) * ghosts;
  // With ghost columns the matrix has a column map of its own, a global ID
  // per column, and an Import: a local ID per ghost received, a local ID and
  // a rank per row sent (about as many rows as ghosts).
  const std::size_t columnMap =
      ghosts > 0 ? columns * sizeof(GlobalId) + ghosts * (sizeof(LocalIndex) + sizeof(LocalIndex) + sizeof(int)) : 0;
  return matrix + krylov * rows * sizeof(double) + halo * sizeof(double) + columnMap + preconditioner;
}

template <int Dim>
PressureSolveStats IsphSolver<Dim>::solve(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain,
                                          const PressurePoisson<Dim>& rows, bool patternChanged)
{
  Trilinos& t = *t_;
  if (patternChanged || !t.system.hasPattern()) {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: graph + symbolic set-up"));
    t.system.buildPattern(particles, domain.neighbors());
    if (t.preconditioner) t.preconditioner->patternChanged(t.system.matrix());
  }
  {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: assemble"));
    t.system.assemble(particles, rows);
  }
  if (t.preconditioner) {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: preconditioner compute"));
    t.preconditioner->valuesChanged();
  }

  PressureSolveStats stats;
  {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: Krylov solve"));
    // The previous pressure is the initial guess; the solution lands in the
    // owned rows of the pressure field itself.
    auto solution = Teuchos::rcpFromRef(particles.owned(fields::pressure));
    auto problem = Teuchos::rcp(new typename Trilinos::Problem(t.system.matrix(), solution, t.system.rightHandSide()));
    if (t.preconditioner) problem->setRightPrec(t.preconditioner->op());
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
    for (int i = 0; i < rows.numRows(); ++i)
      if (rows.row(i) == PressureRow::Fluid) p(i) = std::max(p(i), 0.0);
  }
  domain.updateGhosts({fields::pressure});
  if (rows.hasDirichletRows())
    applyBoundaryPressure(particles, domain, rows);
  else
    removeMeanPressure(particles);  // the system fixed P only up to a constant
  return stats;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(IsphSolver)

}  // namespace nami
