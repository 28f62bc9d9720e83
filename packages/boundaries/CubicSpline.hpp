#pragma once
// A natural cubic spline through samples (t_i, y_i), t strictly increasing:
// y continuous to its second derivative, y'' = 0 at both ends. Outside
// [t_0, t_n-1] it holds the end values (y' = y'' = 0 there; at t_0 and
// t_n-1 the spline's own one-sided values), and its integral
// grows at the end value's rate. Used for tabulated wall motions and inflow
// series (doc/theory.md, sections 14 and 15).
#include <cstddef>
#include <vector>

namespace nami {

class CubicSpline {
 public:
  /// Throws std::invalid_argument unless there are at least 2 samples of
  /// the same count, the times strictly increase and every value is finite.
  CubicSpline(std::vector<double> times, std::vector<double> values);

  double value(double t) const;
  double derivative(double t) const;
  double secondDerivative(double t) const;
  /// The integral of value() from t_0 to t (negative for t < t_0).
  double integral(double t) const;

  double firstTime() const { return t_.front(); }
  double lastTime() const { return t_.back(); }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& values() const { return y_; }

 private:
  /// The interval [t_k, t_k+1] holding t (t inside the table).
  std::size_t interval(double t) const;
  /// The integral over [t_k, t] of interval k.
  double partialIntegral(std::size_t k, double t) const;

  std::vector<double> t_, y_, m_;   ///< samples and the second derivatives at them
  std::vector<double> cumulative_;  ///< the integral from t_0 to each t_i
};

}  // namespace nami
