#pragma once
// Prescribed motions of a rigid wall along a fixed direction: a displacement
// X(t) with its velocity X'(t) and acceleration X''(t), the same on every rank.
//
// SolitaryWavePaddle is Goring's (1978) piston law for a first-order solitary
// wave of height H on still water of depth d: the paddle moves with the
// depth-averaged velocity of the wave it makes,
//
//   X'(t) = c eta / (d + eta),  eta = H sech^2(k s),  s = X(t) - c (t - t_c),
//   k = sqrt(3 H / (4 d^3)),  c = sqrt(g (d + H)),
//
// s being the paddle's position in the frame of the wave. Along s the law
// integrates in closed form (ds/dt = -c d / (d + eta)):
//
//   t(s) = t0 + (s0 - s) / c + H / (c d k) (tanh(k s0) - tanh(k s)),
//   X(s) = H / (d k) (tanh(k s0) - tanh(k s)),
//
// from s0 = theta / k at the start to -s0 at the end, theta = 3.8
// (eta = 0.002 H at both ends); the stroke is S = 2 H tanh(theta) / (d k).
// X'' = -c^2 d^2 eta'(s) / (d + eta)^3 with eta' = -2 H k sech^2(k s) tanh(k s).
// Before the start and after the end the paddle rests.
//
// TabulatedMotion is a natural cubic spline through (t_i, X_i - X_0) samples,
// e.g. a laboratory's paddle record, displacements taken from the first
// sample's (where the scene put the wall): X' is continuous and X'' piecewise
// linear. Before the first sample and after the last the wall rests there.
//
// X = 0 is where the scene placed the wall, for both.
#include <string>
#include <utility>
#include <vector>

#include "boundaries/CubicSpline.hpp"

namespace nami {

class WallMotion {
 public:
  virtual ~WallMotion() = default;
  virtual double displacement(double t) const = 0;  ///< X(t) (m)
  virtual double velocity(double t) const = 0;      ///< X'(t) (m/s)
  virtual double acceleration(double t) const = 0;  ///< X''(t) (m/s^2)
  /// The least and largest X over all time.
  virtual std::pair<double, double> range() const = 0;
};

class SolitaryWavePaddle final : public WallMotion {
 public:
  /// Throws std::invalid_argument unless height > 0, depth > 0 and gravity > 0.
  SolitaryWavePaddle(double height, double depth, double gravity, double startTime);

  double displacement(double t) const override;
  double velocity(double t) const override;
  double acceleration(double t) const override;
  std::pair<double, double> range() const override { return {0.0, stroke()}; }

  double stroke() const;      ///< S (m)
  double duration() const;    ///< how long the paddle moves (s)
  double celerity() const;    ///< c (m/s)
  double wavenumber() const;  ///< k (1/m)
  /// The wave's surface elevation in front of the paddle at t (m).
  double elevation(double t) const;

  static constexpr double theta = 3.8;

 private:
  /// s at time t, by Newton on t(s) (monotone), clamped to [-s0, s0].
  double frameCoordinate(double t) const;
  double timeAt(double s) const;

  double H_, d_, g_, t0_, k_, c_, s0_;
};

class TabulatedMotion final : public WallMotion {
 public:
  /// Throws std::invalid_argument unless there are at least 2 samples, the
  /// times strictly increase and every value is finite.
  TabulatedMotion(std::vector<double> times, std::vector<double> displacements);
  /// Reads rows "t X" (whitespace or comma separated; '#' starts a comment).
  /// Throws std::runtime_error naming the file and the line on a missing or
  /// malformed file.
  static TabulatedMotion fromFile(const std::string& path);

  double displacement(double t) const override;
  double velocity(double t) const override;
  double acceleration(double t) const override;
  std::pair<double, double> range() const override { return range_; }

  double startTime() const { return spline_.firstTime(); }

 private:
  CubicSpline spline_;
  std::pair<double, double> range_;
};

}  // namespace nami
