#pragma once
// Tait's equation of state of weakly compressible SPH (Monaghan 1994;
// Batchelor 1967):
//
//   P = B ((rho / rho0)^gamma - 1),   B = c0^2 rho0 / gamma,   gamma = 7,
//
// and its inverse rho = rho0 (1 + P / B)^(1 / gamma), with which wall
// particles get the density of their extrapolated pressure (Adami et al.
// 2012) and a hydrostatic start its density.
#include <cmath>

namespace nami {

struct TaitEquation {
  double referenceDensity = 1000.0;  ///< rho0
  double soundSpeed = 0.0;           ///< c0
  static constexpr double gamma = 7.0;

  double stiffness() const { return soundSpeed * soundSpeed * referenceDensity / gamma; }  ///< B
  double pressure(double density) const { return stiffness() * (std::pow(density / referenceDensity, gamma) - 1.0); }
  double density(double pressure) const
  {
    return referenceDensity * std::pow(1.0 + pressure / stiffness(), 1.0 / gamma);
  }
};

}  // namespace nami
