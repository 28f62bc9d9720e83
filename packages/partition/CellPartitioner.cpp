#include "partition/CellPartitioner.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Teuchos_Comm.hpp>
#include <Teuchos_CommHelpers.hpp>

#include "core/RawMpi.hpp"
#include "partition/detail/Backends.hpp"

namespace nami {

const std::vector<std::string>& partitionMethodNames()
{
  static const std::vector<std::string> names{"Bisection", "METIS", "RCB"};
  return names;
}

PartitionMethod partitionMethodFromName(const std::string& name)
{
  const auto& names = partitionMethodNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<PartitionMethod>(i);
  throw std::invalid_argument("unknown partition method \"" + name + "\"; accepted: \"Bisection\", \"METIS\", \"RCB\"");
}

const std::string& partitionMethodName(PartitionMethod method)
{
  return partitionMethodNames().at(static_cast<std::size_t>(method));
}

namespace {
template <int Dim>
bool validLoad(const CellGrid<Dim>& grid, const CellLoad<Dim>& load)
{
  for (int a = 0; a < Dim; ++a)
    if (load.cell[a] < 0 || load.cell[a] >= grid.shape()[a]) return false;
  return load.work >= 0.0 && std::isfinite(load.work);
}

// The work of every cell of the grid, summed over ranks: the tables' input.
template <int Dim>
std::vector<double> cellWeights(const CellGrid<Dim>& grid, const std::vector<CellLoad<Dim>>& loads,
                                const Teuchos::Comm<int>& comm)
{
  std::vector<double> weights(grid.numCells(), 0.0);
  for (const CellLoad<Dim>& load : loads) weights[grid.idOf(load.cell)] += load.work;
  MPI_Allreduce(MPI_IN_PLACE, weights.data(), static_cast<int>(weights.size()), MPI_DOUBLE, MPI_SUM, rawMpiComm(comm));
  return weights;
}
}  // namespace

template <int Dim>
CellOwnership<Dim> partitionCells(PartitionMethod method, const CellGrid<Dim>& grid,
                                  const std::vector<CellLoad<Dim>>& loads,
                                  const Teuchos::RCP<const Teuchos::Comm<int>>& comm)
{
  int bad = 0, anyBad = 0;
  for (const CellLoad<Dim>& load : loads) bad = bad || !validLoad(grid, load);
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, bad, Teuchos::outArg(anyBad));
  if (anyBad)
    throw std::invalid_argument(
        "partitionCells: a cell load lies outside the grid or has a work that is negative "
        "or not finite");
  if (comm->getSize() == 1) return CellOwnership<Dim>::single(0);
  if (method == PartitionMethod::Bisection) return detail::bisectCells(grid, loads, comm);

  if (grid.numCells() < comm->getSize())
    throw std::invalid_argument("partitionCells: " + std::to_string(grid.numCells()) + " cells for " +
                                std::to_string(comm->getSize()) + " ranks; " + partitionMethodName(method) +
                                " gives every rank at least one cell");
  if (grid.numCells() > std::numeric_limits<int>::max())
    throw std::invalid_argument("partitionCells: " + std::to_string(grid.numCells()) + " cells; " +
                                partitionMethodName(method) + " tables at most 2^31 - 1 (use \"Bisection\")");
  std::vector<double> weights = cellWeights(grid, loads, *comm);
  double total = 0.0;
  for (double w : weights) total += w;
  // Both libraries need a positive total weight. With no particles at all any
  // split works; unit weights give every rank an equal share of the domain.
  if (!(total > 0.0)) weights.assign(weights.size(), 1.0);
  std::vector<int> owner = method == PartitionMethod::Metis ? detail::metisPartitionCells(grid, weights, comm)
                                                            : detail::rcbPartitionCells(grid, weights, comm);
  return CellOwnership<Dim>::table(grid, std::move(owner));
}

template CellOwnership<2> partitionCells<2>(PartitionMethod, const CellGrid<2>&, const std::vector<CellLoad<2>>&,
                                            const Teuchos::RCP<const Teuchos::Comm<int>>&);
template CellOwnership<3> partitionCells<3>(PartitionMethod, const CellGrid<3>&, const std::vector<CellLoad<3>>&,
                                            const Teuchos::RCP<const Teuchos::Comm<int>>&);

}  // namespace nami
