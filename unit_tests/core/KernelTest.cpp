// Kernel properties against exact facts: integral 1 (quadrature), partition
// of unity and zero gradient sum on a lattice, symmetry, compact support,
// gradient equal to the finite-difference derivative of the value.
#include <Teuchos_UnitTestHarness.hpp>
#include <cmath>

#include "core/Kernel.hpp"

namespace {
using nami::Kernel;
using nami::KernelType;

const KernelType allTypes[] = {KernelType::CubicSpline, KernelType::WendlandC2, KernelType::QuinticSpline};

// Integral over R^Dim of W by the radial midpoint rule (exact up to 1e-9).
template <int Dim>
double radialIntegral(const Kernel<Dim>& w)
{
  const int n = 200000;
  const double dr = w.support() / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * dr;
    const double shell = Dim == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r;
    sum += shell * w.value(r) * dr;
  }
  return sum;
}

// Sum of V W and V grad W over a square/cubic lattice of spacing dx around x0.
template <int Dim>
void latticeSums(const Kernel<Dim>& w, double dx, const double* x0, double& unity, double* grad)
{
  const int m = static_cast<int>(std::ceil(w.support() / dx)) + 1;
  const double vol = std::pow(dx, Dim);
  unity = 0.0;
  for (int a = 0; a < Dim; ++a) grad[a] = 0.0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = (Dim == 3 ? -m : 0); k <= (Dim == 3 ? m : 0); ++k) {
        const double r[3] = {x0[0] - i * dx, x0[1] - j * dx, Dim == 3 ? x0[2] - k * dx : 0.0};
        const double d = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        unity += vol * w.value(d);
        for (int a = 0; a < Dim; ++a) grad[a] += vol * r[a] * w.gradientFactor(d);
      }
}

template <int Dim>
void checkIntegral(Teuchos::FancyOStream& out, bool& success)
{
  for (auto type : allTypes) {
    const Kernel<Dim> w(type, 0.37);
    TEST_FLOATING_EQUALITY(radialIntegral(w), 1.0, 1e-8);
  }
}

template <int Dim>
void checkLattice(Teuchos::FancyOStream& out, bool& success)
{
  const double dx = 0.01;
  const double offsets[3] = {0.0031, 0.0017, 0.0043};  // an off-lattice evaluation point
  for (auto type : allTypes) {
    const Kernel<Dim> w(type, 1.3 * dx);
    double unity, grad[3];
    latticeSums(w, dx, offsets, unity, grad);
    out << nami::kernelTypeName(type) << " Dim " << Dim << ": sum V W = " << unity << "\n";
    TEST_FLOATING_EQUALITY(unity, 1.0, 1e-2);
    // Off-lattice the discrete gradient sum is not exactly zero; at h = 1.3 dx
    // Wendland C2 is the worst of the three (measured 0.026 dx^-1 in 2D).
    for (int a = 0; a < Dim; ++a) TEST_COMPARE(std::abs(grad[a]) * dx, <, 4e-2);
    const double zero[3] = {0.0, 0.0, 0.0};  // on a lattice site the gradient sum cancels exactly
    latticeSums(w, dx, zero, unity, grad);
    for (int a = 0; a < Dim; ++a) TEST_COMPARE(std::abs(grad[a]) * dx, <, 1e-12);
  }
}

template <int Dim>
void checkShape(Teuchos::FancyOStream& out, bool& success)
{
  for (auto type : allTypes) {
    const double h = 0.2;
    const Kernel<Dim> w(type, h);
    TEST_EQUALITY_CONST(w.value(w.support()), 0.0);
    TEST_EQUALITY_CONST(w.value(1.01 * w.support()), 0.0);
    TEST_EQUALITY_CONST(w.gradientFactor(1.01 * w.support()), 0.0);
    TEST_COMPARE(w.value(0.0), >, 0.0);
    double previous = w.value(0.0);
    for (int k = 1; k <= 100; ++k) {  // positive and non-increasing inside the support
      const double r = k * w.support() / 100.0;
      TEST_COMPARE(w.value(r), <=, previous);
      TEST_COMPARE(w.gradientFactor(r), <=, 0.0);
      previous = w.value(r);
    }
    for (int k = 1; k < 60; ++k) {  // F(r) r = dW/dr, by central differences
      const double r = k * w.support() / 60.0, e = 1e-6 * h;
      const double dWdr = (w.value(r + e) - w.value(r - e)) / (2 * e);
      TEST_FLOATING_EQUALITY(w.gradientFactor(r) * r, dWdr, 1e-5);
    }
    const double e = 1e-7 * h;  // the r = 0 value is the limit
    TEST_FLOATING_EQUALITY(w.gradientFactor(0.0), w.gradientFactor(e), 1e-5);
  }
}
}  // namespace

TEUCHOS_UNIT_TEST(Kernel, IntegralIsOne2D)
{
  checkIntegral<2>(out, success);
}
TEUCHOS_UNIT_TEST(Kernel, IntegralIsOne3D)
{
  checkIntegral<3>(out, success);
}
TEUCHOS_UNIT_TEST(Kernel, LatticeUnityAndGradient2D)
{
  checkLattice<2>(out, success);
}
TEUCHOS_UNIT_TEST(Kernel, LatticeUnityAndGradient3D)
{
  checkLattice<3>(out, success);
}
TEUCHOS_UNIT_TEST(Kernel, ShapeSupportDerivative2D)
{
  checkShape<2>(out, success);
}
TEUCHOS_UNIT_TEST(Kernel, ShapeSupportDerivative3D)
{
  checkShape<3>(out, success);
}

TEUCHOS_UNIT_TEST(Kernel, NamesRoundTripAndRejectUnknown)
{
  for (auto type : allTypes) TEST_ASSERT(nami::kernelTypeFromName(nami::kernelTypeName(type)) == type);
  TEST_THROW(nami::kernelTypeFromName("Gaussian"), std::invalid_argument);
}

// Lattice sums against an independent evaluation (a separate Python script
// summing the same Wendland C2 formula over a 2D lattice, recorded in
// doc/theory.md): the mass scaling and the gradient calibration of scenes.
TEUCHOS_UNIT_TEST(Kernel, LatticeSumsWendland2D)
{
  const double dx = 0.01;
  const Kernel<2> w13(KernelType::WendlandC2, 1.3 * dx), w15(KernelType::WendlandC2, 1.5 * dx);
  TEST_FLOATING_EQUALITY(nami::latticeSum(w13, dx), 1.0104731521070873, 1e-10);
  TEST_FLOATING_EQUALITY(nami::latticeSum(w15, dx), 1.0051423407773568, 1e-10);
  TEST_FLOATING_EQUALITY(nami::latticeGradientMoment(w13, dx), 0.963827173549846, 1e-10);
  TEST_FLOATING_EQUALITY(nami::latticeGradientMoment(w15, dx), 0.9922965414754359, 1e-10);
}
