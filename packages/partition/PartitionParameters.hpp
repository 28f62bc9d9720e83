#pragma once
// The "Partition" input sublist: decomposition method and repartitioning threshold.
#include <Teuchos_ParameterList.hpp>

namespace nami {

void declarePartitionParameters(Teuchos::ParameterList& valid);

}  // namespace nami
