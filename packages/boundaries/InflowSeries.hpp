#pragma once
// The water an open boundary lets in or out: the surface elevation eta(t)
// above the still-water level and the depth-uniform velocity u(t) along the
// boundary's axis (positive towards +axis), from a table of rows "t eta" or
// "t eta u" -- the way a shallow-water model (JAGURS, GeoClaw, COMCOT)
// hands a wave to SPH. Without a u column, u = eta sqrt(g / (d + eta)) at
// each sample (the long-wave velocity of a wave running towards +axis).
// Both are natural cubic splines through the samples (CubicSpline), held
// at the end values outside the table; the displacement X(t) = int u dt
// from the first sample is the splines' exact integral, so that the buffer
// particles' positions are a function of t alone (restarts continue to the
// bit).
#include <string>
#include <vector>

#include "boundaries/CubicSpline.hpp"

namespace nami {

class InflowSeries {
 public:
  /// `velocities` empty: u from eta. Throws std::invalid_argument for fewer
  /// than 2 samples, times not increasing, non-finite values, or d + eta <= 0
  /// at a sample.
  InflowSeries(const std::vector<double>& times, const std::vector<double>& elevations,
               const std::vector<double>& velocities, double depth, double gravity);
  /// Reads rows "t eta [u]" (TableFile). Throws std::runtime_error naming the
  /// file and the line, or the sample, on a missing or malformed file.
  static InflowSeries fromFile(const std::string& path, double depth, double gravity);

  double elevation(double t) const { return eta_.value(t); }           ///< eta (m)
  double elevationRate(double t) const { return eta_.derivative(t); }  ///< d eta / dt (m/s)
  double elevationAcceleration(double t) const { return eta_.secondDerivative(t); }
  double velocity(double t) const { return u_.value(t); }           ///< u (m/s)
  double acceleration(double t) const { return u_.derivative(t); }  ///< du/dt (m/s^2)
  double displacement(double t) const { return u_.integral(t); }    ///< X(t) = int u dt from the first sample (m)
  bool velocityGiven() const { return velocityGiven_; }
  /// The least and largest eta at the samples.
  std::pair<double, double> elevationRange() const;

 private:
  CubicSpline eta_, u_;
  bool velocityGiven_;
};

}  // namespace nami
