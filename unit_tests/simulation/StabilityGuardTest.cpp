// The stability guard: EISPH's alpha limit (pi h / 2 H)^2 / 4, lowered under
// Limit, kept with a warning under Warn, untouched under Off and for ISPH;
// time-step settings beyond the stable maps are warned about.
#include <cmath>

#include <Teuchos_UnitTestHarness.hpp>

#include "schemes/EisphScheme.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/StabilityGuard.hpp"

namespace {
using namespace nami;

Teuchos::ParameterList deck(double alpha, const std::string& guard, double cfl = 0.1)
{
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Density Relaxation", alpha);
  input.sublist("Stability").set("Guard", guard);
  input.sublist("Time").set("CFL Number", cfl);
  validateRunInput(input);
  return input;
}

TEUCHOS_UNIT_TEST(StabilityGuard, LimitIsTheLongWaveBound)
{
  // h = 1.5 dx, H = 20 dx: (pi 1.5 / 40)^2 / 4 = 3.4698e-3, which the
  // stability_alpha map brackets (3e-3 stable, 1e-2 unstable).
  TEST_FLOATING_EQUALITY(eisphDensityRelaxationLimit(1.5, 20.0), std::pow(M_PI * 1.5 / 40.0, 2) / 4.0, 1e-14);
  TEST_FLOATING_EQUALITY(eisphDensityRelaxationLimit(1.5, 20.0), 3.4698e-3, 1e-4);
}

TEUCHOS_UNIT_TEST(StabilityGuard, LimitLowersEisphAlphaWarnKeepsItOffIsSilent)
{
  const double h = 0.015, H = 0.3, limit = eisphDensityRelaxationLimit(h, H);  // 1.39e-3
  const auto lowered = applyStabilityGuard(deck(0.01, "Limit"), "EISPH", h, H, 2.4);
  TEST_FLOATING_EQUALITY(lowered.densityRelaxation, StabilityLimits::alphaSafety * limit, 1e-14);
  TEST_EQUALITY(lowered.notes.size(), 1u);
  TEST_ASSERT(lowered.notes[0].find("Nami/Scheme/Density Relaxation") != std::string::npos);
  const auto warned = applyStabilityGuard(deck(0.01, "Warn"), "EISPH", h, H, 2.4);
  TEST_EQUALITY(warned.densityRelaxation, 0.01);
  TEST_EQUALITY(warned.notes.size(), 1u);
  const auto off = applyStabilityGuard(deck(0.01, "Off", 0.9), "EISPH", h, H, 2.4);
  TEST_EQUALITY(off.densityRelaxation, 0.01);
  TEST_EQUALITY(off.notes.size(), 0u);
  const auto isph = applyStabilityGuard(deck(0.01, "Limit"), "ISPH", h, H, 2.4);
  TEST_EQUALITY(isph.densityRelaxation, 0.01);
  TEST_EQUALITY(isph.notes.size(), 0u);
  const auto isphHigh = applyStabilityGuard(deck(0.3, "Limit"), "ISPH", h, H, 2.4);
  TEST_EQUALITY(isphHigh.densityRelaxation, 0.3);  // warned, not changed
  TEST_EQUALITY(isphHigh.notes.size(), 1u);
  const auto below = applyStabilityGuard(deck(0.5 * limit, "Limit"), "EISPH", h, H, 2.4);
  TEST_EQUALITY(below.notes.size(), 0u);
}

TEUCHOS_UNIT_TEST(StabilityGuard, WarnsAboutALargeCflNumber)
{
  // The largest found stable on every map: EISPH 0.15, ISPH 0.1 (doc/theory.md section 6).
  const auto g = applyStabilityGuard(deck(0.0, "Limit", 0.2), "EISPH", 0.01, 0.3, 2.4);
  TEST_EQUALITY(g.notes.size(), 1u);
  TEST_ASSERT(g.notes[0].find("Nami/Time/CFL Number") != std::string::npos);
  TEST_EQUALITY(applyStabilityGuard(deck(0.0, "Limit", 0.15), "EISPH", 0.01, 0.3, 2.4).notes.size(), 0u);
  TEST_EQUALITY(applyStabilityGuard(deck(0.0, "Limit", 0.2), "ISPH", 0.01, 0.3, 2.4).notes.size(), 1u);
  TEST_EQUALITY(applyStabilityGuard(deck(0.0, "Limit", 0.1), "ISPH", 0.01, 0.3, 2.4).notes.size(), 0u);
}

}  // namespace
