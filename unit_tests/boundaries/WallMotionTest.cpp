// The prescribed wall motions (boundaries/WallMotion.hpp):
//  - Goring's solitary-wave paddle: its closed-form X(t), solved by Newton on
//    t(s), against an independent RK4 integration of the paddle law
//    X' = c eta / (d + eta), eta = H sech^2(k (X - c (t - t_c))), written
//    here in the lab frame; X' and X'' against central differences of X; the
//    stroke against the volume of the wave it makes, S d = int eta dx =
//    2 H tanh(theta) / k; at rest before the start and after the end;
//  - the tabulated motion: a natural cubic spline reproduces its samples,
//    a straight line exactly, and sin t sampled every 0.01 on [0, 2 pi]
//    (zero second derivative at both ends, as the natural spline assumes)
//    to the spline's h^4 accuracy; rests outside the table; reads files with
//    comments, commas and blank lines, and names the line or sample of a
//    malformed one.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <Teuchos_UnitTestHarness.hpp>

#include "boundaries/WallMotion.hpp"

namespace {
using namespace nami;

constexpr double g = 9.81;

TEUCHOS_UNIT_TEST(WallMotion, PaddleFollowsItsLaw)
{
  const double H = 0.015, d = 0.1, t0 = 0.25;
  const SolitaryWavePaddle paddle(H, d, g, t0);
  const double k = std::sqrt(3.0 * H / (4.0 * d * d * d)), c = std::sqrt(g * (d + H));
  const double tc = t0 + SolitaryWavePaddle::theta / k / c;  // the crest passes s = 0 then, seen from X = 0
  auto rate = [&](double t, double X) {
    const double ch = std::cosh(k * (X - c * (t - tc)));
    const double eta = H / (ch * ch);
    return c * eta / (d + eta);
  };
  const double T = paddle.duration();
  const int n = 40000;
  const double dt = T / n;
  double X = 0.0, worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * dt;
    const double k1 = rate(t, X), k2 = rate(t + 0.5 * dt, X + 0.5 * dt * k1);
    const double k3 = rate(t + 0.5 * dt, X + 0.5 * dt * k2), k4 = rate(t + dt, X + dt * k3);
    X += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    worst = std::max(worst, std::abs(X - paddle.displacement(t + dt)));
  }
  const double S = paddle.stroke();
  out << "paddle H " << H << " d " << d << ": stroke " << S << " m over " << T << " s; largest |X - X_RK4| / S "
      << worst / S << "\n";
  TEST_COMPARE(worst / S, <=, 1e-9);
  TEST_FLOATING_EQUALITY(S * d, 2.0 * H * std::tanh(SolitaryWavePaddle::theta) / k, 1e-14);
  TEST_FLOATING_EQUALITY(paddle.celerity(), c, 1e-15);

  // X' and X'' against central differences.
  double vWorst = 0.0, aWorst = 0.0, vMax = 0.0, aMax = 0.0;
  const double e = 1e-5;
  for (int i = 1; i < 200; ++i) {
    const double t = t0 + T * i / 200.0;
    const double v = (paddle.displacement(t + e) - paddle.displacement(t - e)) / (2.0 * e);
    const double a = (paddle.velocity(t + e) - paddle.velocity(t - e)) / (2.0 * e);
    vWorst = std::max(vWorst, std::abs(v - paddle.velocity(t)));
    aWorst = std::max(aWorst, std::abs(a - paddle.acceleration(t)));
    vMax = std::max(vMax, std::abs(paddle.velocity(t)));
    aMax = std::max(aMax, std::abs(paddle.acceleration(t)));
  }
  out << "largest speed " << vMax << " m/s (c H / (d + H) = " << c * H / (d + H) << "), |X' - dX/dt| " << vWorst
      << "; largest acceleration " << aMax << " m/s^2, |X'' - dX'/dt| " << aWorst << "\n";
  TEST_COMPARE(vWorst, <=, 1e-8 * vMax);
  TEST_COMPARE(aWorst, <=, 1e-6 * aMax);
  TEST_FLOATING_EQUALITY(vMax, c * H / (d + H), 1e-4);  // at the crest, sampled within T / 200
  // At rest outside [t0, t0 + T].
  TEST_EQUALITY_CONST(paddle.displacement(0.0), 0.0);
  TEST_EQUALITY_CONST(paddle.velocity(t0 + T + 1.0), 0.0);
  TEST_EQUALITY_CONST(paddle.acceleration(t0 + T + 1.0), 0.0);
  TEST_FLOATING_EQUALITY(paddle.displacement(t0 + T + 1.0), S, 1e-15);
  TEST_THROW(SolitaryWavePaddle(0.0, d, g, 0.0), std::invalid_argument);
}

TEUCHOS_UNIT_TEST(WallMotion, TableIsANaturalCubicSpline)
{
  {  // a straight line: exact, relative to the first sample
    const TabulatedMotion line({0.0, 0.5, 1.5, 2.0}, {1.0, 2.0, 4.0, 5.0});
    double worst = 0.0;
    for (int i = 0; i <= 100; ++i) {
      const double t = 0.02 * i;
      worst = std::max({worst, std::abs(line.displacement(t) - 2.0 * t), std::abs(line.acceleration(t))});
      if (t > 0.0 && t < 2.0) worst = std::max(worst, std::abs(line.velocity(t) - 2.0));
    }
    out << "straight line: largest error " << worst << "\n";
    TEST_COMPARE(worst, <=, 1e-14);
    TEST_EQUALITY_CONST(line.range().first, 0.0);
    TEST_FLOATING_EQUALITY(line.range().second, 4.0, 1e-15);
  }
  std::vector<double> t, x;
  const double pi = std::acos(-1.0);
  const int n = 629;  // 0 ... 6.28, every 0.01, then 2 pi
  for (int i = 0; i < n; ++i) {
    t.push_back(0.01 * i);
    x.push_back(std::sin(0.01 * i));
  }
  t.push_back(2.0 * pi);
  x.push_back(0.0);
  const TabulatedMotion wave(t, x);
  double sampleWorst = 0.0, xWorst = 0.0, vWorst = 0.0, aWorst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    sampleWorst = std::max(sampleWorst, std::abs(wave.displacement(t[i]) - x[i]));
  for (int i = 1; i < 3000; ++i) {
    const double s = 2.0 * pi * i / 3000.0;
    xWorst = std::max(xWorst, std::abs(wave.displacement(s) - std::sin(s)));
    vWorst = std::max(vWorst, std::abs(wave.velocity(s) - std::cos(s)));
    aWorst = std::max(aWorst, std::abs(wave.acceleration(s) + std::sin(s)));
  }
  out << "sin t every 0.01: samples " << sampleWorst << ", X " << xWorst << ", X' " << vWorst << ", X'' " << aWorst
      << "\n";
  TEST_COMPARE(sampleWorst, <=, 1e-14);
  TEST_COMPARE(xWorst, <=, 1e-9);  // (5/384) h^4 max|X''''| = 1.3e-10
  TEST_COMPARE(vWorst, <=, 1e-6);
  TEST_COMPARE(aWorst, <=, 1e-3);
  TEST_FLOATING_EQUALITY(wave.range().second, 1.0, 1e-6);
  TEST_FLOATING_EQUALITY(wave.range().first, -1.0, 1e-6);
  TEST_EQUALITY_CONST(wave.velocity(-1.0), 0.0);
  TEST_EQUALITY_CONST(wave.acceleration(7.0), 0.0);
  TEST_EQUALITY_CONST(wave.displacement(7.0), 0.0);
  TEST_THROW(TabulatedMotion({0.0}, {0.0}), std::invalid_argument);
  TEST_THROW(TabulatedMotion({0.0, 0.0}, {0.0, 1.0}), std::invalid_argument);
}

TEUCHOS_UNIT_TEST(WallMotion, TableFiles)
{
  const std::string path = "wall_motion_test_table.txt";
  {
    std::ofstream f(path);
    f << "# paddle record\n0, 0\n\n0.5 0.25   # half way\n1.0, 1.0\n";
  }
  const TabulatedMotion table = TabulatedMotion::fromFile(path);
  TEST_FLOATING_EQUALITY(table.displacement(1.0), 1.0, 1e-15);
  TEST_FLOATING_EQUALITY(table.displacement(0.5), 0.25, 1e-15);
  {
    std::ofstream f(path);
    f << "0 0\n0.5 0.1 7\n";
  }
  std::string message;
  try {
    TabulatedMotion::fromFile(path);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  out << "three numbers on a row: " << message << "\n";
  TEST_ASSERT(message.find("line 2") != std::string::npos);
  {
    std::ofstream f(path);
    f << "0 0\n0.5 0.1\n0.4 0.2\n";
  }
  message.clear();
  try {
    TabulatedMotion::fromFile(path);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  out << "times going back: " << message << "\n";
  TEST_ASSERT(message.find("sample 3") != std::string::npos);
  // A benchmark file's header line (no number first) is skipped; text further down is not.
  {
    std::ofstream f(path);
    f << "time(s)     water surface(m)\n0.0 0.0\n1.0 0.5\n";
  }
  TEST_FLOATING_EQUALITY(TabulatedMotion::fromFile(path).displacement(1.0), 0.5, 1e-15);
  {
    std::ofstream f(path);
    f << "0.0 0.0\ntime(s) X(m)\n1.0 0.5\n";
  }
  message.clear();
  try {
    TabulatedMotion::fromFile(path);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  TEST_ASSERT(message.find("line 2: 'time(s)' is not a number") != std::string::npos);
  std::remove(path.c_str());
  TEST_THROW(TabulatedMotion::fromFile("no_such_table.txt"), std::runtime_error);
}

}  // namespace
