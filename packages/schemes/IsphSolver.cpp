#include "schemes/IsphSolver.hpp"

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_MultiVector.hpp>

#include "core/TpetraCompat.hpp"
#include "input/InputValidation.hpp"
#include "schemes/BoundaryPressure.hpp"
#include "schemes/PressureLevel.hpp"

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
  // Row i of the matrix holds the diagonal and the neighbour list of i, so it
  // starts at list.offsets()[i] + i. Inside a row the columns are sorted; these
  // say where each coefficient sits in the value array while the pattern lasts.
  std::vector<std::size_t> neighbourSlot;  ///< of neighbour-list entry k
  std::vector<std::size_t> diagonalSlot;   ///< of row i

  void buildPattern(const ParticleSet<Dim>& particles, const NeighborList<Dim>& list);
  void assemble(const NeighborList<Dim>& list, const PressurePoisson<Dim>& rows, ConstFieldView pressure);
};

template <int Dim>
void IsphSolver<Dim>::Trilinos::buildPattern(const ParticleSet<Dim>& particles, const NeighborList<Dim>& list)
{
  using LocalGraph = typename Matrix::local_graph_device_type;
  const int n = list.numRows();
  const int* offsets = list.offsets();
  const int* indices = list.indices();
  const std::size_t entries = list.numPairs() + n;
  typename LocalGraph::row_map_type::non_const_type rowPointers(
      Kokkos::ViewAllocateWithoutInitializing("ISPH row pointers"), n + 1);
  typename LocalGraph::entries_type::non_const_type columns(Kokkos::ViewAllocateWithoutInitializing("ISPH columns"),
                                                            entries);
  const auto hostRowPointers = Kokkos::create_mirror_view(rowPointers);
  const auto hostColumns = Kokkos::create_mirror_view(columns);
  neighbourSlot.resize(list.numPairs());
  diagonalSlot.resize(n);
  std::vector<std::pair<LocalIndex, int>> row;  // (column, list entry; -1 for the diagonal)
  for (int i = 0; i < n; ++i) {
    const std::size_t begin = offsets[i] + i;
    hostRowPointers(i) = begin;
    row.assign(1, {i, -1});
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) row.emplace_back(indices[k], k);
    std::sort(row.begin(), row.end());
    for (std::size_t e = 0; e < row.size(); ++e) {
      hostColumns(begin + e) = row[e].first;
      (row[e].second < 0 ? diagonalSlot[i] : neighbourSlot[row[e].second]) = begin + e;
    }
  }
  hostRowPointers(n) = entries;
  Kokkos::deep_copy(rowPointers, hostRowPointers);
  Kokkos::deep_copy(columns, hostColumns);
  const typename Matrix::local_matrix_device_type::values_type values("ISPH values", entries);
  // Columns are local indices of the overlap map (owned, then ghosts), and the
  // particles' halo Import is exactly the domain-to-column Import the matrix
  // needs: the expert fill-complete takes it instead of building another,
  // which would cost a round of communication per rebuild.
  matrix = Teuchos::rcp(new Matrix(particles.ownedMap(), particles.overlapMap(), rowPointers, columns, values));
  matrix->expertStaticFillComplete(particles.ownedMap(), particles.ownedMap(), particles.haloImport());
  rhs = Teuchos::rcp(new MV(particles.ownedMap(), 1));
}

template <int Dim>
void IsphSolver<Dim>::Trilinos::assemble(const NeighborList<Dim>& list, const PressurePoisson<Dim>& rows,
                                         ConstFieldView pressure)
{
  // The values go straight into the fill-complete matrix's own storage: the
  // pattern is unchanged, so no resumeFill/fillComplete is needed, and apply()
  // and the preconditioner's compute() read that storage. Entries outside the
  // support this step stay in the pattern with value 0. Fluid rows are
  // negated so that the diagonal is positive:
  //   -sum_j A_ij P_i + sum_j A_ij P_j = -B_i.
  const auto valueView = matrix->getLocalMatrixHost().values;
  double* values = valueView.data();
  std::fill(values, values + valueView.extent(0), 0.0);
  auto b = rhs->getLocalViewHost(Tpetra::Access::OverwriteAll);
  const int* offsets = list.offsets();
  const int* indices = list.indices();
  for (int i = 0; i < rows.numRows(); ++i) {
    // PressurePoisson visits the neighbours of row i in list order, skipping
    // those outside the support, so a cursor finds each one's list entry.
    int k = offsets[i];
    auto slot = [&](int j) {
      while (indices[k] != j) ++k;
      return neighbourSlot[k++];
    };
    double diagonal = 1.0, source = 0.0;
    switch (rows.row(i)) {
      case PressureRow::Fluid: {
        double sumA = 0.0;
        rows.forEachFluidCoefficient(i, [&](int j, double a) {
          values[slot(j)] = a;
          sumA += a;
        });
        if (sumA != 0.0) {
          diagonal = -sumA;
          source = -rows.source(i);
        } else {  // no neighbour inside the support: P_i = 0
          std::fill(values + offsets[i] + i, values + offsets[i + 1] + i + 1, 0.0);
        }
        break;
      }
      case PressureRow::Surface:
        break;
      case PressureRow::Boundary:
        // Wall and dummy pressures enter the solve as known values (their
        // current ones) and are extrapolated from the new fluid pressure
        // afterwards, as in EISPH. Coupling the Adami rows into the matrix
        // instead makes it singular for a fluid particle whose neighbours
        // are walls that extrapolate from that particle alone (a film on a
        // wall after an impact); held fixed, the fluid block stays an M-matrix.
        source = pressure(i);
        break;
    }
    values[diagonalSlot[i]] = diagonal;
    b(i, 0) = source;
  }
}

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
  t_->preconditionerType = takeType(preconditioner, t_->preconditionerParameters, "CHEBYSHEV");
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
  const std::size_t entries = tpetra::localNumEntries(*t_->matrix), rows = tpetra::localNumRows(*t_->matrix);
  // Matrix values, column indices and row pointers; the slot maps; the
  // right-hand side; and, as an allowance for the preconditioner, as much
  // again as the matrix (an ILU(0) factor; Chebyshev holds a few vectors).
  return entries * (2 * (sizeof(double) + sizeof(LocalIndex)) + sizeof(std::size_t)) +
         rows * (2 * sizeof(std::size_t) + sizeof(double));
}

template <int Dim>
PressureSolveStats IsphSolver<Dim>::solve(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain,
                                          const PressurePoisson<Dim>& rows, bool patternChanged)
{
  const auto& list = domain.neighbors();
  const int n = rows.numRows();
  Trilinos& t = *t_;
  if (patternChanged || t.matrix.is_null()) {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: graph + symbolic set-up"));
    t.buildPattern(particles, list);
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
    t.assemble(list, rows, std::as_const(particles).field(fields::pressure));
  }
  if (!t.preconditioner.is_null()) {
    Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewTimer("Nami: ISPH: preconditioner compute"));
    t.preconditioner->compute();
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
  if (rows.hasDirichletRows())
    applyBoundaryPressure(particles, domain, rows);
  else
    removeMeanPressure(particles);  // the system fixed P only up to a constant
  return stats;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(IsphSolver)

}  // namespace nami
