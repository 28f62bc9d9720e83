#pragma once
// The time-step rule: the smallest of the advective (CFL), viscous and
// body-force limits, or a fixed step.
#include <Teuchos_ParameterList.hpp>

namespace nami {

struct TimeStepControl {
  double cfl = 0.1;
  double referenceVelocity = 0.0;  ///< U floor of the CFL rule (m/s)
  double viscousNumber = 0.125;
  double forceNumber = 0.25;
  double fixed = 0.0;

  /// From a validated "Time" sublist; `referenceVelocity` replaces a 0 there.
  static TimeStepControl fromParameters(const Teuchos::ParameterList& timeList, double referenceVelocity);

  /// dt for smoothing length h, fastest particle maxSpeed, viscosity nu, |g|.
  double timeStep(double h, double maxSpeed, double nu, double gravity) const;
};

}  // namespace nami
