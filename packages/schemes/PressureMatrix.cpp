#include "schemes/PressureMatrix.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include "core/TpetraCompat.hpp"

namespace nami {

template <int Dim>
PressureMatrix<Dim>::PressureMatrix() = default;

template <int Dim>
PressureMatrix<Dim>::~PressureMatrix() = default;

template <int Dim>
bool PressureMatrix<Dim>::hasPattern() const
{
  return !matrix_.is_null();
}

template <int Dim>
void PressureMatrix<Dim>::buildPattern(const ParticleSet<Dim>& particles, const NeighborList<Dim>& list)
{
  using LocalGraph = typename Matrix::local_graph_device_type;
  const int n = list.numRows();
  const std::size_t entries = list.numPairs() + n;
  typename LocalGraph::row_map_type::non_const_type rowPointers(
      Kokkos::ViewAllocateWithoutInitializing("ISPH row pointers"), n + 1);
  typename LocalGraph::entries_type::non_const_type columns(Kokkos::ViewAllocateWithoutInitializing("ISPH columns"),
                                                            entries);
  const auto hostRowPointers = Kokkos::create_mirror_view(rowPointers);
  const auto hostColumns = Kokkos::create_mirror_view(columns);
  std::vector<LocalIndex> row;
  std::size_t begin = 0;
  for (int i = 0; i < n; ++i) {
    // Row i holds the diagonal and the neighbours of i, sorted by column.
    hostRowPointers(i) = begin;
    row.assign(1, i);
    list.forEachNeighbor(i, [&](int j) { row.push_back(j); });
    std::sort(row.begin(), row.end());
    std::copy(row.begin(), row.end(), &hostColumns(begin));
    begin += row.size();
  }
  hostRowPointers(n) = entries;
  Kokkos::deep_copy(rowPointers, hostRowPointers);
  Kokkos::deep_copy(columns, hostColumns);
  const typename Matrix::local_matrix_device_type::values_type values("ISPH values", entries);
  // Columns are local indices of the overlap map (owned, then ghosts), and the
  // particles' halo Import is exactly the domain-to-column Import the matrix
  // needs: the expert fill-complete takes it instead of building another,
  // which would cost a round of communication per rebuild.
  matrix_ = Teuchos::rcp(new Matrix(particles.ownedMap(), particles.overlapMap(), rowPointers, columns, values));
  matrix_->expertStaticFillComplete(particles.ownedMap(), particles.ownedMap(), particles.haloImport());
  rhs_ = Teuchos::rcp(new MultiVector(particles.ownedMap(), 1));
}

template <int Dim>
void PressureMatrix<Dim>::release()
{
  matrix_ = Teuchos::null;
  rhs_ = Teuchos::null;
}

template <int Dim>
void PressureMatrix<Dim>::assemble(const ParticleSet<Dim>& particles, const PressurePoisson<Dim>& rows)
{
  // The values go straight into the fill-complete matrix's own storage: the
  // pattern is unchanged, so no resumeFill/fillComplete is needed, and apply()
  // and the preconditioner's compute() read that storage. Entries outside the
  // support this step, and the eliminated Dirichlet columns, stay in the
  // pattern with value 0.
  const ConstFieldView pressure = particles.field(fields::pressure);
  const auto valueView = matrix_->getLocalMatrixHost().values;
  double* values = valueView.data();
  std::fill(values, values + valueView.extent(0), 0.0);
  auto b = rhs_->getLocalViewHost(Tpetra::Access::OverwriteAll);
  const auto graph = matrix_->getLocalMatrixHost().graph;
  const auto* rowPointers = graph.row_map.data();
  const LocalIndex* columns = graph.entries.data();
  for (int i = 0; i < rows.numRows(); ++i) {
    double* row = values + rowPointers[i];
    const LocalIndex* rowColumns = columns + rowPointers[i];
    const std::size_t length = rowPointers[i + 1] - rowPointers[i];
    // Where column j sits in the sorted row (a pair listed twice, possible
    // only across a periodic box narrower than two supports, shares a slot).
    const auto slot = [&](int j) {
      return static_cast<std::size_t>(std::lower_bound(rowColumns, rowColumns + length, j) - rowColumns);
    };
    double diagonal = 1.0, source = 0.0;
    switch (rows.row(i)) {
      case PressureRow::Fluid: {
        double sumA = 0.0, known = 0.0;
        rows.forEachFluidCoefficient(i, [&](int j, double a) {
          sumA += a;
          if (rows.isUnknown(j))
            row[slot(j)] += a;
          else
            known += a * pressure(j);
        });
        if (sumA != 0.0) {
          diagonal = -sumA;
          source = -rows.source(i) - known;
        } else {  // no neighbour inside the support: P_i = 0
          std::fill(row, row + length, 0.0);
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
        // wall after an impact).
        source = pressure(i);
        break;
    }
    row[slot(i)] = diagonal;
    b(i, 0) = source;
  }
}

template <int Dim>
std::size_t PressureMatrix<Dim>::bytes() const
{
  if (matrix_.is_null()) return 0;
  const std::size_t entries = tpetra::localNumEntries(*matrix_), rows = tpetra::localNumRows(*matrix_);
  return entries * (sizeof(double) + sizeof(LocalIndex)) + (rows + 1) * sizeof(std::size_t) + rows * sizeof(double);
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(PressureMatrix)

}  // namespace nami
