#pragma once
// METIS back end of partitionCells (internal: not installed with the package).
#include <vector>

#include <Teuchos_RCP.hpp>

#include "core/CellGrid.hpp"

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami::detail {

/// Graph partition of the cells; cellWeights are validated and sum to > 0.
template <int Dim>
std::vector<int> metisPartitionCells(const CellGrid<Dim>& grid, const std::vector<double>& cellWeights,
                                     const Teuchos::RCP<const Teuchos::Comm<int>>& comm);

}  // namespace nami::detail
