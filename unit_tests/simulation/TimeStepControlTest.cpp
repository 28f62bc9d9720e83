// The time-step rule (simulation/TimeStepControl.hpp) on constructed
// states: dt = min(CFL h / max(u_max, U_ref), Viscous Number h^2 / nu,
// Force Number sqrt(h / |g|)), each limit where it binds; a fixed step
// overrides them; none of them (no speed, no viscosity, no gravity) leaves
// no limit. And the rule read from a validated "Time" sublist, whose
// Reference Velocity 0 takes the scene's U_ref.
#include <cmath>
#include <limits>

#include <Teuchos_UnitTestHarness.hpp>

#include "simulation/InputSchema.hpp"
#include "simulation/TimeStepControl.hpp"

namespace {
using namespace nami;

constexpr double h = 0.015, tolerance = 1e-15;

TimeStepControl rule()
{
  TimeStepControl c;
  c.cfl = 0.2;
  c.referenceVelocity = 2.0;
  c.viscousNumber = 0.125;
  c.forceNumber = 0.25;
  return c;
}

TEUCHOS_UNIT_TEST(TimeStepControl, AdvectiveLimitFromTheFasterOfParticleAndReference)
{
  const TimeStepControl c = rule();
  // Force limit 0.25 sqrt(0.015 / 9.81) = 9.8e-3 s, far above the CFL's 1.5e-3 s.
  TEST_FLOATING_EQUALITY(c.timeStep(h, 0.5, 0.0, 9.81), 0.2 * h / 2.0, tolerance);   // U_ref floors a slow flow
  TEST_FLOATING_EQUALITY(c.timeStep(h, 5.0, 0.0, 9.81), 0.2 * h / 5.0, tolerance);   // the fastest particle
  TEST_FLOATING_EQUALITY(c.timeStep(h, 5.0, 1e-6, 9.81), 0.2 * h / 5.0, tolerance);  // 0.125 h^2/nu = 28 s
}

TEUCHOS_UNIT_TEST(TimeStepControl, ViscousLimitBindsForAViscousFlow)
{
  const TimeStepControl c = rule();
  const double nu = 0.1;  // 0.125 h^2 / nu = 2.8e-4 s < CFL 1.5e-3 s
  TEST_FLOATING_EQUALITY(c.timeStep(h, 1.0, nu, 9.81), 0.125 * h * h / nu, tolerance);
}

TEUCHOS_UNIT_TEST(TimeStepControl, ForceLimitBindsForStrongGravity)
{
  TimeStepControl c = rule();
  c.referenceVelocity = 0.0;
  const double g = 1e4;  // 0.25 sqrt(h / g) = 3.1e-4 s < CFL 0.2 h / 1 = 3e-3 s
  TEST_FLOATING_EQUALITY(c.timeStep(h, 1.0, 0.0, g), 0.25 * std::sqrt(h / g), tolerance);
}

TEUCHOS_UNIT_TEST(TimeStepControl, FixedStepOverridesTheRules)
{
  TimeStepControl c = rule();
  c.fixed = 1e-2;  // larger than every limit: still the fixed step
  TEST_EQUALITY_CONST(c.timeStep(h, 100.0, 1.0, 1e4), 1e-2);
}

TEUCHOS_UNIT_TEST(TimeStepControl, NoLimitWithoutSpeedViscosityOrGravity)
{
  TimeStepControl c = rule();
  c.referenceVelocity = 0.0;
  TEST_EQUALITY_CONST(c.timeStep(h, 0.0, 0.0, 0.0), std::numeric_limits<double>::infinity());
}

TEUCHOS_UNIT_TEST(TimeStepControl, ReadFromTheTimeSublist)
{
  Teuchos::ParameterList input("Nami");
  input.sublist("Time").set("CFL Number", 0.3);
  input.sublist("Time").set("Viscous Number", 0.2);
  input.sublist("Time").set("Force Number", 0.4);
  validateRunInput(input);
  const TimeStepControl scene = TimeStepControl::fromParameters(input.sublist("Time"), 2.4);
  TEST_EQUALITY_CONST(scene.cfl, 0.3);
  TEST_EQUALITY_CONST(scene.viscousNumber, 0.2);
  TEST_EQUALITY_CONST(scene.forceNumber, 0.4);
  TEST_EQUALITY_CONST(scene.fixed, 0.0);
  TEST_EQUALITY_CONST(scene.referenceVelocity, 2.4);  // Reference Velocity 0: the scene's sqrt(2 g H)
  input.sublist("Time").set("Reference Velocity", 1.5);
  input.sublist("Time").set("Fixed Time Step", 1e-4);
  const TimeStepControl given = TimeStepControl::fromParameters(input.sublist("Time"), 2.4);
  TEST_EQUALITY_CONST(given.referenceVelocity, 1.5);
  TEST_EQUALITY_CONST(given.timeStep(h, 1.0, 0.0, 9.81), 1e-4);
}

}  // namespace
