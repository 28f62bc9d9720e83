#include "partition/detail/Backends.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <metis.h>
#include <Teuchos_CommHelpers.hpp>

namespace nami::detail {

namespace {
// Cells and their 3^Dim - 1 neighbours as METIS' CSR graph: these are the
// pairs whose particles interact, so a cut edge is a pair of cells that need
// ghost exchange between ranks.
template <int Dim>
void buildCellGraph(const CellGrid<Dim>& grid, std::vector<idx_t>& xadj, std::vector<idx_t>& adjncy)
{
  const CellId numCells = grid.numCells();
  xadj.assign(1, 0);
  xadj.reserve(numCells + 1);
  for (CellId id = 0; id < numCells; ++id) {
    grid.forEachNeighborCell(grid.indexOf(id), [&](const typename CellGrid<Dim>::Index& n) {
      const CellId neighbor = grid.idOf(n);
      if (neighbor != id) adjncy.push_back(static_cast<idx_t>(neighbor));
    });
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
}

// METIS balances integers: scale by 16 (so fractional weights such as a
// wall particle's keep two significant bits) and round, but keep every
// non-empty cell non-empty so the total stays > 0. METIS sums weights in
// idx_t; scale down if the total would come near its range.
std::vector<idx_t> integerWeights(const std::vector<double>& cellWeights)
{
  double total = 0.0;
  for (double w : cellWeights) total += w;
  const double limit = 0.25 * std::numeric_limits<idx_t>::max();
  const double scale = 16.0 * total > limit ? limit / total : 16.0;
  std::vector<idx_t> weights(cellWeights.size());
  for (std::size_t c = 0; c < cellWeights.size(); ++c) {
    const auto rounded = static_cast<idx_t>(std::llround(scale * cellWeights[c]));
    weights[c] = cellWeights[c] > 0.0 ? std::max<idx_t>(1, rounded) : 0;
  }
  return weights;
}
}  // namespace

template <int Dim>
std::vector<int> metisPartitionCells(const CellGrid<Dim>& grid, const std::vector<double>& cellWeights,
                                     const Teuchos::RCP<const Teuchos::Comm<int>>& comm)
{
  // Checked on every rank alike, so that all of them throw rather than wait in the broadcast.
  const double maxEdges = static_cast<double>(grid.numCells()) * (std::pow(3.0, Dim) - 1.0);
  if (maxEdges > std::numeric_limits<idx_t>::max())
    throw std::runtime_error("METIS partition: " + std::to_string(grid.numCells()) +
                             " cells exceed METIS' 32-bit index range");

  // Serial METIS on rank 0, answer broadcast: the whole grid's graph fits one
  // rank for workstation-size runs. A ParMETIS path (each rank building the
  // graph of its own cells) would replace this for cluster-size grids.
  std::vector<int> owner(cellWeights.size(), 0);
  int status = METIS_OK;
  if (comm->getRank() == 0) {
    std::vector<idx_t> xadj, adjncy;
    buildCellGraph(grid, xadj, adjncy);
    std::vector<idx_t> vwgt = integerWeights(cellWeights);
    idx_t numVertices = static_cast<idx_t>(grid.numCells());
    idx_t numConstraints = 1;
    idx_t numParts = comm->getSize();
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_UFACTOR] = 10;  // allow 1% imbalance (default 3%)
    options[METIS_OPTION_SEED] = 1;      // the same partition on every run
    // No METIS_OPTION_CONTIG: with empty regions of the grid it can fail.
    idx_t edgeCut = 0;
    std::vector<idx_t> part(cellWeights.size());
    status = METIS_PartGraphKway(&numVertices, &numConstraints, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                                 nullptr, &numParts, nullptr, nullptr, options, &edgeCut, part.data());
    for (std::size_t c = 0; c < part.size(); ++c) owner[c] = static_cast<int>(part[c]);
  }
  Teuchos::broadcast<int, int>(*comm, 0, 1, &status);
  if (status != METIS_OK) throw std::runtime_error("METIS_PartGraphKway failed with status " + std::to_string(status));
  Teuchos::broadcast<int, int>(*comm, 0, static_cast<int>(owner.size()), owner.data());
  return owner;
}

template std::vector<int> metisPartitionCells<2>(const CellGrid<2>&, const std::vector<double>&,
                                                 const Teuchos::RCP<const Teuchos::Comm<int>>&);
template std::vector<int> metisPartitionCells<3>(const CellGrid<3>&, const std::vector<double>&,
                                                 const Teuchos::RCP<const Teuchos::Comm<int>>&);

}  // namespace nami::detail
