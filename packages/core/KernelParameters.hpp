#pragma once
// The "Kernel" input sublist: which smoothing kernel, and h relative to the
// particle spacing.
#include <Teuchos_ParameterList.hpp>

#include "core/Kernel.hpp"

namespace nami {

void declareKernelParameters(Teuchos::ParameterList& valid);

/// Kernel of a validated "Kernel" sublist for particle spacing dx.
template <int Dim>
Kernel<Dim> kernelFromParameters(const Teuchos::ParameterList& kernelList, double dx);

}  // namespace nami
