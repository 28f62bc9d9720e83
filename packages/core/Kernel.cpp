#include "core/Kernel.hpp"

#include <cmath>
#include <stdexcept>

#include "core/Dimension.hpp"

namespace nami {

namespace {
// sigma_Dim for the shape functions in Kernel.hpp (support in units of h).
double normalisation(KernelType type, int dim)
{
  const double pi = M_PI;
  switch (type) {
    case KernelType::CubicSpline:
      return dim == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi;
    case KernelType::WendlandC2:
      return dim == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);
    case KernelType::QuinticSpline:
      return dim == 2 ? 7.0 / (478.0 * pi) : 1.0 / (120.0 * pi);
  }
  return 0.0;
}

double supportRatioOf(KernelType type)
{
  return type == KernelType::QuinticSpline ? 3.0 : 2.0;
}
}  // namespace

const std::vector<std::string>& kernelTypeNames()
{
  static const std::vector<std::string> names{"Cubic Spline", "Wendland C2", "Quintic Spline"};
  return names;
}

KernelType kernelTypeFromName(const std::string& name)
{
  const auto& names = kernelTypeNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<KernelType>(i);
  throw std::invalid_argument("unknown kernel \"" + name +
                              "\"; accepted: \"Cubic Spline\", \"Wendland C2\", \"Quintic Spline\"");
}

const std::string& kernelTypeName(KernelType type)
{
  return kernelTypeNames().at(static_cast<std::size_t>(type));
}

template <int Dim>
Kernel<Dim>::Kernel(KernelType type, double smoothingLength)
    : type_(type),
      h_(smoothingLength),
      invH_(1.0 / smoothingLength),
      sigma_(normalisation(type, Dim) / std::pow(smoothingLength, Dim)),
      gradientSigma_(sigma_ * invH_ * invH_),
      supportRatio_(supportRatioOf(type))
{
  if (!(smoothingLength > 0.0))
    throw std::invalid_argument("kernel smoothing length must be > 0, got " + std::to_string(smoothingLength));
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(Kernel)

namespace {
// Sum of f(x0, r) * dx^Dim over the lattice points x_k of spacing dx within the
// kernel support (x0 their first coordinate, r their distance to the origin).
template <int Dim, class F>
double sumOverLattice(const Kernel<Dim>& kernel, double dx, F&& f)
{
  const int m = static_cast<int>(std::ceil(kernel.support() / dx));
  const int kMax = Dim == 3 ? m : 0;
  double sum = 0.0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -kMax; k <= kMax; ++k) sum += f(i * dx, dx * std::sqrt(double(i * i + j * j + k * k)));
  return sum * std::pow(dx, Dim);
}
}  // namespace

template <int Dim>
double latticeSum(const Kernel<Dim>& kernel, double dx)
{
  return sumOverLattice(kernel, dx, [&](double, double r) { return kernel.value(r); });
}

template <int Dim>
double latticeGradientMoment(const Kernel<Dim>& kernel, double dx)
{
  return sumOverLattice(kernel, dx, [&](double x0, double r) { return -x0 * x0 * kernel.gradientFactor(r); }) /
         latticeSum(kernel, dx);
}

template <int Dim>
double latticeLaplacianMoment(const Kernel<Dim>& kernel, double dx, double eta2)
{
  return sumOverLattice(kernel, dx,
                        [&](double x0, double r) {
                          return r > 0.0 ? -x0 * x0 * kernel.gradientFactor(r) * r * r / (r * r + eta2) : 0.0;
                        }) /
         latticeSum(kernel, dx);
}

template double latticeLaplacianMoment<2>(const Kernel<2>&, double, double);
template double latticeLaplacianMoment<3>(const Kernel<3>&, double, double);
template double latticeGradientMoment<2>(const Kernel<2>&, double);
template double latticeGradientMoment<3>(const Kernel<3>&, double);
template double latticeSum<2>(const Kernel<2>&, double);
template double latticeSum<3>(const Kernel<3>&, double);

}  // namespace nami
