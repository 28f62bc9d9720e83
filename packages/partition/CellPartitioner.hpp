#pragma once
// Domain decomposition of the background grid. Ownership in Nami is by cell
// (CellOwnership): a particle belongs to the owner of its cell, so balancing
// the work in the cells balances the ranks.
#include <string>
#include <vector>

#include <Teuchos_RCP.hpp>

#include "core/CellGrid.hpp"
#include "partition/CellOwnership.hpp"

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

/// Bisection: Nami's distributed recursive bisection of the occupied cells
/// (partition/BisectionPartitioner.cpp), the ownership a tree of ranks - 1
/// cuts. METIS (k-way partition of the whole cell graph on rank 0) and RCB
/// (Zoltan2's recursive coordinate bisection of every cell) answer with a
/// table over every cell of the grid: for grids that fit one node.
enum class PartitionMethod { Bisection, Metis, Rcb };

/// Names used in the input ("Bisection", "METIS", "RCB"), in enum order.
const std::vector<std::string>& partitionMethodNames();
/// Throws std::invalid_argument, listing the accepted names, for an unknown name.
PartitionMethod partitionMethodFromName(const std::string& name);
const std::string& partitionMethodName(PartitionMethod method);

/// Work found in one cell on this rank.
template <int Dim>
struct CellLoad {
  typename CellGrid<Dim>::Index cell{};
  double work = 0.0;  ///< finite, >= 0
};

/// The owner of every cell, the same on every rank. `loads` are this rank's
/// share of the work: a cell may appear on several ranks and several times,
/// its work is the sum. With no work at all, the cells are split evenly.
/// Collective over comm; throws std::invalid_argument on every rank alike for
/// a load outside the grid or a work that is negative or not finite.
template <int Dim>
CellOwnership<Dim> partitionCells(PartitionMethod method, const CellGrid<Dim>& grid,
                                  const std::vector<CellLoad<Dim>>& loads,
                                  const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

}  // namespace nami
