// The natural cubic spline (boundaries/CubicSpline.hpp) and the inflow
// series on it (boundaries/InflowSeries.hpp), against closed forms: the
// spline reproduces its samples, its second derivative is linear between
// them and 0 at the ends, and its integral matches the exact antiderivative
// of a cubic it reproduces exactly (a natural spline reproduces a linear
// function; a finely sampled smooth function to O(h^4)); the series' u
// from eta is eta sqrt(g / (d + eta)) at the samples; table files give
// errors naming the line.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <Teuchos_UnitTestHarness.hpp>

#include "boundaries/CubicSpline.hpp"
#include "boundaries/InflowSeries.hpp"

namespace {
using namespace nami;

TEUCHOS_UNIT_TEST(CubicSpline, LinearDataIsReproducedWithItsIntegral)
{
  // y = 2 + 3 t: a natural spline reproduces it exactly; int_0^t = 2 t + 1.5 t^2.
  const CubicSpline s({0.0, 0.3, 1.0, 1.7}, {2.0, 2.9, 5.0, 7.1});
  for (double t : {0.0, 0.1, 0.5, 1.2, 1.7}) {
    TEST_FLOATING_EQUALITY(s.value(t), 2.0 + 3.0 * t, 1e-13);
    TEST_FLOATING_EQUALITY(s.derivative(t) + 1.0, 4.0, 1e-13);
    TEST_COMPARE(std::abs(s.secondDerivative(t)), <=, 1e-12);
    TEST_COMPARE(std::abs(s.integral(t) - (2.0 * t + 1.5 * t * t)), <=, 1e-13);
  }
  // Outside: held at the end values, the integral growing at their rate.
  TEST_FLOATING_EQUALITY(s.value(-1.0), 2.0, 1e-15);
  TEST_FLOATING_EQUALITY(s.integral(-1.0), -2.0, 1e-15);
  TEST_FLOATING_EQUALITY(s.integral(2.7), 2.0 * 1.7 + 1.5 * 1.7 * 1.7 + 7.1, 1e-13);
  TEST_THROW(CubicSpline({0.0}, {1.0}), std::invalid_argument);
  TEST_THROW(CubicSpline({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
}

TEUCHOS_UNIT_TEST(CubicSpline, SmoothDataToFourthOrderWithItsIntegral)
{
  // y = sin t sampled every h = 0.01 on [0, 3]; int_0^t sin = 1 - cos t.
  std::vector<double> t, y;
  for (int i = 0; i <= 300; ++i) {
    t.push_back(0.01 * i);
    y.push_back(std::sin(0.01 * i));
  }
  const CubicSpline s(t, y);
  double valueWorst = 0.0, integralWorst = 0.0, samplesWorst = 0.0;
  for (int i = 0; i < 300; ++i) samplesWorst = std::max(samplesWorst, std::abs(s.value(t[i]) - y[i]));
  // Away from the ends, where the natural condition y'' = 0 is not sin's.
  for (double x = 0.5; x <= 2.5; x += 0.00317) {
    valueWorst = std::max(valueWorst, std::abs(s.value(x) - std::sin(x)));
    integralWorst = std::max(integralWorst, std::abs(s.integral(x) - (1.0 - std::cos(x))));
  }
  out << "samples " << samplesWorst << ", value " << valueWorst << ", integral " << integralWorst << "\n";
  TEST_COMPARE(samplesWorst, <=, 1e-15);
  TEST_COMPARE(valueWorst, <=, 1e-9);  // (5/384) h^4 max|y''''| = 1.3e-10
  // The end condition's error (y''(0) = 0 is sin's, y''(3) = -sin 3 is not)
  // decays into the interior; the integral collects it from t = 0.
  TEST_COMPARE(integralWorst, <=, 1e-8);
}

TEUCHOS_UNIT_TEST(InflowSeries, VelocityFromTheElevationAndFiles)
{
  const double d = 0.2, g = 9.81;
  const InflowSeries series({0.0, 1.0, 2.0, 3.0}, {0.0, 0.05, -0.02, 0.0}, {}, d, g);
  TEST_ASSERT(!series.velocityGiven());
  TEST_FLOATING_EQUALITY(series.velocity(1.0), 0.05 * std::sqrt(g / 0.25), 1e-14);
  TEST_FLOATING_EQUALITY(series.velocity(2.0), -0.02 * std::sqrt(g / 0.18), 1e-14);
  TEST_FLOATING_EQUALITY(series.elevation(1.0), 0.05, 1e-15);
  TEST_FLOATING_EQUALITY(series.elevationRange().second, 0.05, 1e-15);
  TEST_FLOATING_EQUALITY(series.elevationRange().first, -0.02, 1e-15);
  TEST_THROW(InflowSeries({0.0, 1.0}, {0.0, -0.3}, {}, d, g), std::invalid_argument);  // d + eta < 0

  const std::string path = "inflow_series_test.txt";
  {
    std::ofstream f(path);
    f << "# t eta u\n0, 0, 0.1\n\n5 0.01 0.12  # later\n";
  }
  const InflowSeries fromFile = InflowSeries::fromFile(path, d, g);
  TEST_ASSERT(fromFile.velocityGiven());
  TEST_FLOATING_EQUALITY(fromFile.velocity(5.0), 0.12, 1e-15);
  TEST_FLOATING_EQUALITY(fromFile.displacement(5.0), 0.55, 1e-14);  // linear u: trapezoid
  std::string message;
  {
    std::ofstream f(path);
    f << "0 0 0.1\n1 0.02\n";
  }
  try {
    InflowSeries::fromFile(path, d, g);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  out << "rows of different widths: " << message << "\n";
  TEST_ASSERT(message.find("line 2") != std::string::npos);
  {
    std::ofstream f(path);
    f << "0 0\n1 x\n";
  }
  message.clear();
  try {
    InflowSeries::fromFile(path, d, g);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  out << "not a number: " << message << "\n";
  TEST_ASSERT(message.find("line 2") != std::string::npos && message.find("'x'") != std::string::npos);
  std::remove(path.c_str());
  TEST_THROW(InflowSeries::fromFile("no_such_series.txt", d, g), std::runtime_error);
}

}  // namespace
