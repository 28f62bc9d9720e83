#include "boundaries/WallMotion.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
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

TabulatedMotion::TabulatedMotion(std::vector<double> times, std::vector<double> displacements)
    : t_(std::move(times)), x_(std::move(displacements))
{
  const std::size_t n = t_.size();
  if (n < 2 || x_.size() != n) throw std::invalid_argument("needs at least 2 samples (t, X)");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t_[i]) || !std::isfinite(x_[i]))
      throw std::invalid_argument("sample " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(t_[i] > t_[i - 1]))
      throw std::invalid_argument("times must increase strictly (sample " + std::to_string(i + 1) + ")");
  }
  const double origin = x_.front();
  for (double& x : x_) x -= origin;
  // Natural spline: m_0 = m_{n-1} = 0; the tridiagonal system for the inner
  // second derivatives solved by the Thomas algorithm.
  m_.assign(n, 0.0);
  if (n > 2) {
    std::vector<double> diagonal(n, 0.0), rhs(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double left = t_[i] - t_[i - 1], right = t_[i + 1] - t_[i];
      diagonal[i] = 2.0 * (left + right);
      rhs[i] = 6.0 * ((x_[i + 1] - x_[i]) / right - (x_[i] - x_[i - 1]) / left);
    }
    for (std::size_t i = 2; i + 1 < n; ++i) {
      const double left = t_[i] - t_[i - 1];  // sub- and super-diagonal entries
      const double w = left / diagonal[i - 1];
      diagonal[i] -= w * left;
      rhs[i] -= w * rhs[i - 1];
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
      const double right = t_[i + 1] - t_[i];
      m_[i] = (rhs[i] - right * m_[i + 1]) / diagonal[i];
      if (i == 1) break;
    }
  }
  // The extremes: every sample, and the spline between them at 16 points each.
  range_ = {0.0, 0.0};
  for (std::size_t k = 0; k + 1 < n; ++k)
    for (int j = 0; j <= 16; ++j) {
      const double x = displacement(t_[k] + (t_[k + 1] - t_[k]) * j / 16.0);
      range_.first = std::min(range_.first, x);
      range_.second = std::max(range_.second, x);
    }
}

TabulatedMotion TabulatedMotion::fromFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  std::vector<double> t, x;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double a = 0.0, b = 0.0;
    std::string rest;
    if (!(row >> a)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank
      throw std::runtime_error("'" + path + "' line " + std::to_string(number) + ": expected two numbers, t and X");
    }
    if (!(row >> b) || (row >> rest))
      throw std::runtime_error("'" + path + "' line " + std::to_string(number) + ": expected two numbers, t and X");
    t.push_back(a);
    x.push_back(b);
  }
  try {
    return TabulatedMotion(std::move(t), std::move(x));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("'" + path + "': " + e.what());
  }
}

std::size_t TabulatedMotion::interval(double t) const
{
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - t_.begin());
  return std::min(std::max<std::size_t>(k, 1), t_.size() - 1) - 1;
}

double TabulatedMotion::displacement(double t) const
{
  if (t <= t_.front()) return x_.front();
  if (t >= t_.back()) return x_.back();
  const std::size_t k = interval(t);
  const double h = t_[k + 1] - t_[k];
  const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  return a * x_[k] + b * x_[k + 1] + ((a * a * a - a) * m_[k] + (b * b * b - b) * m_[k + 1]) * h * h / 6.0;
}

double TabulatedMotion::velocity(double t) const
{
  if (t <= t_.front() || t >= t_.back()) return 0.0;
  const std::size_t k = interval(t);
  const double h = t_[k + 1] - t_[k];
  const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  return (x_[k + 1] - x_[k]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m_[k] + (3.0 * b * b - 1.0) / 6.0 * h * m_[k + 1];
}

double TabulatedMotion::acceleration(double t) const
{
  if (t <= t_.front() || t >= t_.back()) return 0.0;
  const std::size_t k = interval(t);
  const double h = t_[k + 1] - t_[k];
  const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  return a * m_[k] + b * m_[k + 1];
}

}  // namespace nami
