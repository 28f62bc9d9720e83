#include "simulation/TimeStepControl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nami {

TimeStepControl TimeStepControl::fromParameters(const Teuchos::ParameterList& timeList, double referenceVelocity)
{
  TimeStepControl c;
  c.cfl = timeList.get<double>("CFL Number");
  c.referenceVelocity = timeList.get<double>("Reference Velocity");
  if (c.referenceVelocity == 0.0) c.referenceVelocity = referenceVelocity;
  c.viscousNumber = timeList.get<double>("Viscous Number");
  c.forceNumber = timeList.get<double>("Force Number");
  c.fixed = timeList.get<double>("Fixed Time Step");
  return c;
}

double TimeStepControl::timeStep(double h, double maxSpeed, double nu, double gravity) const
{
  if (fixed > 0.0) return fixed;
  double dt = std::numeric_limits<double>::infinity();
  const double u = std::max(maxSpeed, referenceVelocity);
  if (u > 0.0) dt = std::min(dt, cfl * h / u);
  if (nu > 0.0) dt = std::min(dt, viscousNumber * h * h / nu);
  if (gravity > 0.0) dt = std::min(dt, forceNumber * std::sqrt(h / gravity));
  return dt;
}

}  // namespace nami
