#pragma once
// The run-level input sublists: "Physics" (gravity, viscosity), "Time" (end
// time and time-step rule), "Stability" (blow-up detection), "Probes"
// (sensors and gauges), "Run" (the memory limit) and "Output" (snapshots,
// checkpoints, progress).
#include <Teuchos_ParameterList.hpp>

namespace nami {

void declareRunParameters(Teuchos::ParameterList& valid, int dim);

}  // namespace nami
