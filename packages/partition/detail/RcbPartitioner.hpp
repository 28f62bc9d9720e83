#pragma once
// Recursive coordinate bisection back end of partitionCells (internal: not
// installed with the package).
#include <vector>

#include <Teuchos_RCP.hpp>

#include "core/CellGrid.hpp"

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami::detail {

/// Geometric partition of the cell centres; cellWeights are validated and sum to > 0.
template <int Dim>
std::vector<int> rcbPartitionCells(const CellGrid<Dim>& grid, const std::vector<double>& cellWeights,
                                   const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

}  // namespace nami::detail
