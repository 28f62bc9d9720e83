#pragma once
// The back ends of partitionCells (internal: not installed with the package).
// Loads are validated when these are called.
#include <vector>

#include <Teuchos_RCP.hpp>

#include "partition/CellPartitioner.hpp"

namespace nami::detail {

/// Distributed recursive bisection of the occupied cells.
template <int Dim>
CellOwnership<Dim> bisectCells(const CellGrid<Dim>& grid, const std::vector<CellLoad<Dim>>& loads,
                               const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

/// METIS k-way graph partition of the cells; cellWeights (one per cell, the
/// same on every rank) sum to > 0.
template <int Dim>
std::vector<int> metisPartitionCells(const CellGrid<Dim>& grid, const std::vector<double>& cellWeights,
                                     const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

/// Zoltan2 recursive coordinate bisection of the cell centres; cellWeights as for METIS.
template <int Dim>
std::vector<int> rcbPartitionCells(const CellGrid<Dim>& grid, const std::vector<double>& cellWeights,
                                   const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

}  // namespace nami::detail
