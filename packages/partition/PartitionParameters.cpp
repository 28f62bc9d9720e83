#include "partition/PartitionParameters.hpp"

#include "input/ParameterSpec.hpp"
#include "partition/CellPartitioner.hpp"

namespace nami {

void declarePartitionParameters(Teuchos::ParameterList& valid)
{
  auto& list = addSublist(valid, "Partition", "Decomposition of the background cell grid over MPI ranks");
  addEnum(list, "Method", "METIS", partitionMethodNames(),
          "METIS: k-way partition of the cell graph weighted by particle counts; RCB: Zoltan2 recursive coordinate "
          "bisection of the cells, weighted likewise");
  addNumber(list, "Imbalance Threshold", 1.1, 1.0, 100.0,
            "Repartition at a rebuild when max/mean owned particles over ranks exceeds this");
}

}  // namespace nami
