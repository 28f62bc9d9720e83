#include "core/KernelParameters.hpp"

#include "input/ParameterSpec.hpp"

namespace nami {

void declareKernelParameters(Teuchos::ParameterList& valid)
{
  auto& list = addSublist(valid, "Kernel", "The SPH smoothing kernel");
  addEnum(list, "Type", "Wendland C2", kernelTypeNames(),
          "Kernel function; Wendland C2 has no pairing instability, cubic and quintic splines are the classics");
  addNumber(list, "Smoothing Length Ratio", 1.5, 0.8, 4.0, "Smoothing length h over particle spacing dx");
}

template <int Dim>
Kernel<Dim> kernelFromParameters(const Teuchos::ParameterList& kernelList, double dx)
{
  return Kernel<Dim>(kernelTypeFromName(kernelList.get<std::string>("Type")),
                     kernelList.get<double>("Smoothing Length Ratio") * dx);
}

template Kernel<2> kernelFromParameters<2>(const Teuchos::ParameterList&, double);
template Kernel<3> kernelFromParameters<3>(const Teuchos::ParameterList&, double);

}  // namespace nami
