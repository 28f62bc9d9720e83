#include "boundaries/CubicSpline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nami {

CubicSpline::CubicSpline(std::vector<double> times, std::vector<double> values)
    : t_(std::move(times)), y_(std::move(values))
{
  const std::size_t n = t_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("needs at least 2 samples");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t_[i]) || !std::isfinite(y_[i]))
      throw std::invalid_argument("sample " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(t_[i] > t_[i - 1]))
      throw std::invalid_argument("times must increase strictly (sample " + std::to_string(i + 1) + ")");
  }
  // m_0 = m_{n-1} = 0; the tridiagonal system for the inner second
  // derivatives solved by the Thomas algorithm.
  m_.assign(n, 0.0);
  if (n > 2) {
    std::vector<double> diagonal(n, 0.0), rhs(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double left = t_[i] - t_[i - 1], right = t_[i + 1] - t_[i];
      diagonal[i] = 2.0 * (left + right);
      rhs[i] = 6.0 * ((y_[i + 1] - y_[i]) / right - (y_[i] - y_[i - 1]) / left);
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
  cumulative_.assign(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) cumulative_[k + 1] = cumulative_[k] + partialIntegral(k, t_[k + 1]);
}

std::size_t CubicSpline::interval(double t) const
{
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - t_.begin());
  return std::min(std::max<std::size_t>(k, 1), t_.size() - 1) - 1;
}

double CubicSpline::value(double t) const
{
  if (t <= t_.front()) return y_.front();
  if (t >= t_.back()) return y_.back();
  const std::size_t k = interval(t);
  const double h = t_[k + 1] - t_[k];
  const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  return a * y_[k] + b * y_[k + 1] + ((a * a * a - a) * m_[k] + (b * b * b - b) * m_[k + 1]) * h * h / 6.0;
}

double CubicSpline::derivative(double t) const
{
  if (t < t_.front() || t > t_.back()) return 0.0;
  const std::size_t k = interval(t);
  const double h = t_[k + 1] - t_[k];
  const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  return (y_[k + 1] - y_[k]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m_[k] + (3.0 * b * b - 1.0) / 6.0 * h * m_[k + 1];
}

double CubicSpline::secondDerivative(double t) const
{
  if (t < t_.front() || t > t_.back()) return 0.0;
  const std::size_t k = interval(t);
  const double h = t_[k + 1] - t_[k];
  const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  return a * m_[k] + b * m_[k + 1];
}

double CubicSpline::partialIntegral(std::size_t k, double t) const
{
  // With a = (t_k+1 - s)/h, b = (s - t_k)/h: the antiderivative in s of
  // a y_k + b y_k+1 + ((a^3 - a) m_k + (b^3 - b) m_k+1) h^2/6, from t_k.
  const double h = t_[k + 1] - t_[k];
  const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  const auto A = [&](double a_) {
    return -h * (0.5 * a_ * a_ * y_[k] + (0.25 * a_ * a_ * a_ * a_ - 0.5 * a_ * a_) * m_[k] * h * h / 6.0);
  };
  const auto B = [&](double b_) {
    return h * (0.5 * b_ * b_ * y_[k + 1] + (0.25 * b_ * b_ * b_ * b_ - 0.5 * b_ * b_) * m_[k + 1] * h * h / 6.0);
  };
  return (A(a) - A(1.0)) + (B(b) - B(0.0));
}

double CubicSpline::integral(double t) const
{
  if (t <= t_.front()) return (t - t_.front()) * y_.front();
  if (t >= t_.back()) return cumulative_.back() + (t - t_.back()) * y_.back();
  const std::size_t k = interval(t);
  return cumulative_[k] + partialIntegral(k, t);
}

}  // namespace nami
