#pragma once
// The back ends of partitionCells (internal: not installed with the package).
// cellWeights are validated and sum to > 0 when these are called.
#include <vector>

#include <Teuchos_RCP.hpp>

#include "core/CellGrid.hpp"

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami::detail {

/// METIS k-way graph partition of the cells.
template <int Dim>
std::vector<int> metisPartitionCells(const CellGrid<Dim>& grid, const std::vector<double>& cellWeights,
                                     const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

/// Zoltan2 recursive coordinate bisection of the cell centres.
template <int Dim>
std::vector<int> rcbPartitionCells(const CellGrid<Dim>& grid, const std::vector<double>& cellWeights,
                                   const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

}  // namespace nami::detail
