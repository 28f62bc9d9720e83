#include "boundaries/WallMotion.hpp"

#include "boundaries/TableFile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace nami {

namespace {
double sech2(double x)
{
  const double c = std::cosh(x);
  return 1.0 / (c * c);
}
}  // namespace

SolitaryWavePaddle::SolitaryWavePaddle(double height, double depth, double gravity, double startTime)
    : H_(height), d_(depth), g_(gravity), t0_(startTime)
{
  if (!(height > 0.0) || !(depth > 0.0) || !(gravity > 0.0))
    throw std::invalid_argument("solitary-wave paddle: needs height > 0, depth > 0 and gravity > 0");
  k_ = std::sqrt(3.0 * H_ / (4.0 * d_ * d_ * d_));
  c_ = std::sqrt(g_ * (d_ + H_));
  s0_ = theta / k_;
}

double SolitaryWavePaddle::stroke() const
{
  return 2.0 * H_ * std::tanh(theta) / (d_ * k_);
}

double SolitaryWavePaddle::celerity() const
{
  return c_;
}

double SolitaryWavePaddle::wavenumber() const
{
  return k_;
}

double SolitaryWavePaddle::timeAt(double s) const
{
  return t0_ + (s0_ - s) / c_ + H_ / (c_ * d_ * k_) * (std::tanh(k_ * s0_) - std::tanh(k_ * s));
}

double SolitaryWavePaddle::duration() const
{
  return timeAt(-s0_) - t0_;
}

double SolitaryWavePaddle::frameCoordinate(double t) const
{
  if (t <= t0_) return s0_;
  const double end = timeAt(-s0_);
  if (t >= end) return -s0_;
  // t(s) falls monotonically, with slope between -(d + H)/(c d) and -1/c:
  // Newton kept inside the bracket [lo, hi], which bisection shrinks when a
  // Newton step would leave it.
  double lo = -s0_, hi = s0_;
  double s = s0_ - 2.0 * s0_ * (t - t0_) / (end - t0_);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double f = timeAt(s) - t;  // > 0: t(s) is later than t, so the root lies above s
    if (f > 0.0)
      lo = s;
    else
      hi = s;
    const double slope = -(d_ + H_ * sech2(k_ * s)) / (c_ * d_);
    double next = s - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) <= 1e-15 * s0_) return next;
    s = next;
  }
  return s;
}

double SolitaryWavePaddle::displacement(double t) const
{
  const double s = frameCoordinate(t);
  return H_ / (d_ * k_) * (std::tanh(k_ * s0_) - std::tanh(k_ * s));
}

double SolitaryWavePaddle::elevation(double t) const
{
  if (t <= t0_ || t >= timeAt(-s0_)) return 0.0;
  return H_ * sech2(k_ * frameCoordinate(t));
}

double SolitaryWavePaddle::velocity(double t) const
{
  const double eta = elevation(t);
  return c_ * eta / (d_ + eta);
}

double SolitaryWavePaddle::acceleration(double t) const
{
  if (t <= t0_ || t >= timeAt(-s0_)) return 0.0;
  const double s = frameCoordinate(t);
  const double eta = H_ * sech2(k_ * s);
  const double slope = -2.0 * H_ * k_ * sech2(k_ * s) * std::tanh(k_ * s);  // d eta / d s
  const double depth = d_ + eta;
  return -c_ * c_ * d_ * d_ * slope / (depth * depth * depth);
}

namespace {
std::vector<double> fromFirst(std::vector<double> x)
{
  const double origin = x.empty() ? 0.0 : x.front();
  for (double& v : x) v -= origin;
  return x;
}
}  // namespace

TabulatedMotion::TabulatedMotion(std::vector<double> times, std::vector<double> displacements)
    : spline_(std::move(times), fromFirst(std::move(displacements)))
{
  // The extremes: every sample, and the spline between them at 16 points each.
  const auto& t = spline_.times();
  range_ = {0.0, 0.0};
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    for (int j = 0; j <= 16; ++j) {
      const double x = displacement(t[k] + (t[k + 1] - t[k]) * j / 16.0);
      range_.first = std::min(range_.first, x);
      range_.second = std::max(range_.second, x);
    }
}

TabulatedMotion TabulatedMotion::fromFile(const std::string& path)
{
  auto columns = readTableColumns(path, 2, 2, "t and X");
  try {
    return TabulatedMotion(std::move(columns[0]), std::move(columns[1]));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("'" + path + "': " + e.what());
  }
}

double TabulatedMotion::displacement(double t) const
{
  return spline_.value(t);
}

double TabulatedMotion::velocity(double t) const
{
  return spline_.derivative(t);
}

double TabulatedMotion::acceleration(double t) const
{
  return spline_.secondDerivative(t);
}

}  // namespace nami
