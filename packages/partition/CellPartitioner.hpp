#pragma once
// Domain decomposition of the global background grid. Ownership in Nami is by
// cell: every rank holds the same owner[cellId], and a particle belongs to the
// owner of its cell, so balancing cell weights (particle counts) balances work.
#include <string>
#include <vector>

#include <Teuchos_RCP.hpp>

#include "core/CellGrid.hpp"

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

enum class PartitionMethod { Metis, Rcb };

/// Names used in the input ("METIS", "RCB"), in enum order.
const std::vector<std::string>& partitionMethodNames();
/// Throws std::invalid_argument, listing the accepted names, for an unknown name.
PartitionMethod partitionMethodFromName(const std::string& name);
const std::string& partitionMethodName(PartitionMethod method);

/// Owner rank of every cell of the grid, identical on every rank. cellWeights
/// (one per cell, >= 0) must be the same on every rank, i.e. already summed
/// over ranks by the caller; if all are 0, the cells are split evenly. The grid
/// needs at least one cell per rank.
/// Collective over comm.
template <int Dim>
std::vector<int> partitionCells(PartitionMethod method, const CellGrid<Dim>& grid,
                                const std::vector<double>& cellWeights,
                                const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

/// max / mean of the per-rank total weight under owner (1 = perfect balance).
double imbalance(const std::vector<int>& owner, const std::vector<double>& cellWeights, int numRanks);

}  // namespace nami
