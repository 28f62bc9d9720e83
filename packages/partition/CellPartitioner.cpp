#include "partition/CellPartitioner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Teuchos_Comm.hpp>

#include "partition/detail/Backends.hpp"

namespace nami {

const std::vector<std::string>& partitionMethodNames()
{
  static const std::vector<std::string> names{"METIS", "RCB"};
  return names;
}

PartitionMethod partitionMethodFromName(const std::string& name)
{
  const auto& names = partitionMethodNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<PartitionMethod>(i);
  throw std::invalid_argument("unknown partition method \"" + name + "\"; accepted: \"METIS\", \"RCB\"");
}

const std::string& partitionMethodName(PartitionMethod method)
{
  return partitionMethodNames().at(static_cast<std::size_t>(method));
}

template <int Dim>
std::vector<int> partitionCells(PartitionMethod method, const CellGrid<Dim>& grid,
                                const std::vector<double>& cellWeights,
                                const Teuchos::RCP<const Teuchos::Comm<int>>& comm)
{
  if (static_cast<CellId>(cellWeights.size()) != grid.numCells())
    throw std::invalid_argument("partitionCells: " + std::to_string(cellWeights.size()) + " weights for " +
                                std::to_string(grid.numCells()) + " cells");
  if (grid.numCells() < comm->getSize())
    throw std::invalid_argument("partitionCells: " + std::to_string(grid.numCells()) + " cells for " +
                                std::to_string(comm->getSize()) + " ranks; every rank needs at least one cell");
  double total = 0.0;
  for (double w : cellWeights) {
    if (!(w >= 0.0 && std::isfinite(w)))
      throw std::invalid_argument("partitionCells: cell weights must be finite and >= 0");
    total += w;
  }
  if (comm->getSize() == 1) return std::vector<int>(cellWeights.size(), 0);

  // Both libraries need a positive total weight. With no particles at all any
  // split works; unit weights give every rank an equal share of the domain.
  const std::vector<double> unitWeights(total > 0.0 ? 0 : cellWeights.size(), 1.0);
  const std::vector<double>& weights = total > 0.0 ? cellWeights : unitWeights;
  switch (method) {
    case PartitionMethod::Metis:
      return detail::metisPartitionCells(grid, weights, comm);
    case PartitionMethod::Rcb:
      return detail::rcbPartitionCells(grid, weights, comm);
  }
  throw std::invalid_argument("partitionCells: unknown partition method");
}

double imbalance(const std::vector<int>& owner, const std::vector<double>& cellWeights, int numRanks)
{
  if (owner.size() != cellWeights.size())
    throw std::invalid_argument("imbalance: " + std::to_string(owner.size()) + " owners for " +
                                std::to_string(cellWeights.size()) + " weights");
  if (numRanks < 1) throw std::invalid_argument("imbalance: number of ranks must be >= 1");
  std::vector<double> load(numRanks, 0.0);
  for (std::size_t c = 0; c < owner.size(); ++c) {
    if (owner[c] < 0 || owner[c] >= numRanks)
      throw std::invalid_argument("imbalance: owner " + std::to_string(owner[c]) + " outside [0, " +
                                  std::to_string(numRanks) + ")");
    load[owner[c]] += cellWeights[c];
  }
  double total = 0.0;
  for (double l : load) total += l;
  if (total == 0.0) return 1.0;  // nothing to balance
  return *std::max_element(load.begin(), load.end()) / (total / numRanks);
}

template std::vector<int> partitionCells<2>(PartitionMethod, const CellGrid<2>&, const std::vector<double>&,
                                            const Teuchos::RCP<const Teuchos::Comm<int>>&);
template std::vector<int> partitionCells<3>(PartitionMethod, const CellGrid<3>&, const std::vector<double>&,
                                            const Teuchos::RCP<const Teuchos::Comm<int>>&);

}  // namespace nami
