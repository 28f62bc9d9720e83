#include "partition/detail/Backends.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_Details_initializeKokkos.hpp>
#include <Zoltan2_BasicVectorAdapter.hpp>
#include <Zoltan2_PartitioningProblem.hpp>

namespace nami::detail {

template <int Dim>
std::vector<int> rcbPartitionCells(const CellGrid<Dim>& grid, const std::vector<double>& cellWeights,
                                   const Teuchos::RCP<const Teuchos::Comm<int>>& comm)
{
  using Adapter = Zoltan2::BasicVectorAdapter<Zoltan2::BasicUserTypes<double, int, GlobalId>>;
  // Zoltan2's adapters hold Kokkos views, and nothing else may have started
  // Kokkos yet. This is what every Tpetra::Map constructor calls: a no-op once
  // Kokkos runs, otherwise it starts Kokkos and finalizes it at exit.
  Tpetra::Details::initializeKokkos();

  // Zoltan2 needs each cell from exactly one rank: each hands in a contiguous
  // block of cell ids, so the grid is split once, without communication. Empty
  // cells go in with weight 0: they then fall into the region around them, so
  // a rank also owns the empty space next to its particles, where they move.
  const int rank = comm->getRank(), size = comm->getSize();
  const CellId numCells = grid.numCells();
  const CellId first = numCells * rank / size, last = numCells * (rank + 1) / size;
  const int numLocal = static_cast<int>(last - first);
  std::vector<GlobalId> ids(numLocal);
  std::vector<double> coords(static_cast<std::size_t>(numLocal) * Dim), weights(numLocal);
  for (int i = 0; i < numLocal; ++i) {
    ids[i] = first + i;
    weights[i] = cellWeights[first + i];
    const Point<Dim> x = grid.centerOf(grid.indexOf(first + i));
    for (int a = 0; a < Dim; ++a) coords[static_cast<std::size_t>(i) * Dim + a] = x[a];
  }
  Adapter adapter(numLocal, ids.data(), &coords[0], &coords[1], Dim == 3 ? &coords[2] : nullptr, Dim, Dim, Dim, true,
                  weights.data(), 1);

  Teuchos::ParameterList params;
  params.set("algorithm", "rcb");
  params.set("imbalance_tolerance", 1.01);
  params.set("num_global_parts", size);
  params.set("debug_level", "no_status");
  // Zoltan2's rcb runs old Zoltan, which prints its parameter table unless told to be quiet.
  params.sublist("zoltan_parameters").set("DEBUG_LEVEL", "0");
  Zoltan2::PartitioningProblem<Adapter> problem(&adapter, &params, comm);
  problem.solve();
  const int* parts = problem.getSolution().getPartListView();

  // Each rank fills its block, zeros elsewhere; the max over ranks is the whole vector.
  std::vector<int> mine(numCells, 0), owner(numCells, 0);
  for (int i = 0; i < numLocal; ++i) mine[first + i] = parts[i];
  Teuchos::reduceAll<int, int>(*comm, Teuchos::REDUCE_MAX, static_cast<int>(numCells), mine.data(), owner.data());
  return owner;
}

template std::vector<int> rcbPartitionCells<2>(const CellGrid<2>&, const std::vector<double>&,
                                               const Teuchos::RCP<const Teuchos::Comm<int>>&);
template std::vector<int> rcbPartitionCells<3>(const CellGrid<3>&, const std::vector<double>&,
                                               const Teuchos::RCP<const Teuchos::Comm<int>>&);

}  // namespace nami::detail
