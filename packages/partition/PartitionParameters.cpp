#include "partition/PartitionParameters.hpp"

#include "input/ParameterSpec.hpp"
#include "partition/CellPartitioner.hpp"

namespace nami {

void declarePartitionParameters(Teuchos::ParameterList& valid)
{
  auto& list = addSublist(valid, "Partition", "Decomposition of the background cell grid over MPI ranks");
  addEnum(list, "Method", "Bisection", partitionMethodNames(),
          "Bisection: recursive bisection of the occupied cells, weighted by their work, computed on all ranks "
          "together with nothing sized by the grid (a tree of ranks - 1 cuts); METIS: k-way partition of the cell "
          "graph on rank 0; RCB: Zoltan2 recursive coordinate bisection of every cell. METIS and RCB hold an "
          "owner table over every cell of the grid on every rank: for grids that fit one node");
  addNumber(list, "Imbalance Threshold", 1.1, 1.0, 100.0,
            "Repartition at a rebuild when max/mean owned work over ranks exceeds this times the max/mean the last "
            "partition reached, where that is above 1 (work: particles weighted as in 'Boundary Weight')");
  addNumber(list, "Boundary Weight", 0.25, 0.01, 1.0,
            "Work of a wall or dummy particle relative to a fluid particle, in the cell weights of the partition "
            "and in the imbalance measure. The schemes' pair loops run over fluid rows; a wall row only "
            "extrapolates its pressure (doc/performance.md); 1 balances particle counts");
}

}  // namespace nami
