// WCSPH where it is computed: Tait's equation and its inverse; and the
// density diffusion of a still tank. From rest in hydrostatic balance the
// continuity term is zero (u = 0) and, with Fourtakas et al.'s correction,
// each pair's diffusion term vanishes (rho_j - rho_i = rho^H_ji), near the
// free surface as in the bulk, up to Tait's curvature: the correction is
// linear in depth, the inverse of Tait's equation bends by P / B, 1.8 % at
// this tank's bottom. Without the correction the truncated supports at the
// surface change the density by 3.8e-6 rho0 in the first step (measured with
// it removed); with it the change must stay below 2e-7 rho0, 1.8 % of that
// with a margin of 3 (measured 5.3e-8). And the density limits
// (DualSPHysics' RhopOut): two fluid particles set outside [0.7, 1.3] rho0
// are excluded in the step that sees them and gone after the next rebuild,
// counted once in the summary; no other particle is lost.
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"
#include "wcsph/TaitEquation.hpp"

namespace {
using namespace nami;

TEUCHOS_UNIT_TEST(Wcsph, TaitEquationAndItsInverse)
{
  const TaitEquation tait{1000.0, 30.0};
  TEST_FLOATING_EQUALITY(tait.stiffness(), 30.0 * 30.0 * 1000.0 / 7.0, 1e-15);
  TEST_FLOATING_EQUALITY(tait.pressure(1010.0), tait.stiffness() * (std::pow(1.01, 7.0) - 1.0), 1e-14);
  TEST_EQUALITY(tait.pressure(1000.0), 0.0);
  for (double p : {-1000.0, 0.0, 2943.0, 1e5})
    TEST_FLOATING_EQUALITY(tait.pressure(tait.density(p)) + 1.0, p + 1.0, 1e-12);
  // Small P: rho - rho0 = P / c0^2 to first order.
  TEST_FLOATING_EQUALITY(tait.density(10.0) - 1000.0, 10.0 / (30.0 * 30.0), 1e-4);
}

TEUCHOS_UNIT_TEST(Wcsph, StillTankKeepsItsHydrostaticDensity)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", std::string("WCSPH"));
  input.sublist("Scene").set("Particle Spacing", 0.02);
  input.sublist("Time").set("Maximum Steps", 1);
  input.sublist("Output").set("Snapshot Interval", 0.0);
  input.sublist("Output").set("Directory", "wcsph_still_np" + std::to_string(comm->getSize()));
  validateRunInput(input);
  Simulation<2> sim(comm, input);
  const auto densities = [&] {
    std::map<GlobalId, double> out;
    const ConstFieldView rho = std::as_const(sim.particles()).field(fields::density);
    const ConstFieldView kind = std::as_const(sim.particles()).field(fields::kind);
    for (int i = 0; i < sim.particles().numOwned(); ++i)
      if (kind(i) == static_cast<double>(ParticleKind::Fluid)) out[sim.particles().id(i)] = rho(i);
    return out;
  };
  const auto before = densities();
  std::ostringstream log;
  sim.run(log);
  const auto after = densities();
  double largest = 0.0, deepest = 0.0;
  for (const auto& [id, rho] : after) {
    TEST_ASSERT(before.count(id) == 1);  // no migration in one step
    largest = std::max(largest, std::abs(rho - before.at(id)) / 1000.0);
    deepest = std::max(deepest, before.at(id) / 1000.0 - 1.0);
  }
  double globalLargest = 0.0, globalDeepest = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, largest, Teuchos::outArg(globalLargest));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, deepest, Teuchos::outArg(globalDeepest));
  out << "largest |rho^1 - rho^0| / rho0 = " << globalLargest << ", deepest rho^0 / rho0 - 1 = " << globalDeepest
      << "\n";
  TEST_ASSERT(globalDeepest > 1e-4);  // the start is hydrostatic, not uniform
  TEST_ASSERT(globalLargest < 2e-7);
}

TEUCHOS_UNIT_TEST(Wcsph, ParticlesOutsideTheDensityLimitsAreExcluded)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", std::string("WCSPH"));
  input.sublist("Scene").set("Particle Spacing", 0.02);
  input.sublist("Time").set("Maximum Steps", 2);
  input.sublist("Output").set("Snapshot Interval", 0.0);
  const std::string directory = "wcsph_excluded_np" + std::to_string(comm->getSize());
  input.sublist("Output").set("Directory", directory);
  validateRunInput(input);
  Simulation<2> sim(comm, input);
  auto& particles = sim.particles();
  const GlobalId before = particles.numGlobal();
  const std::map<GlobalId, double> outside{{100, 0.65}, {200, 1.35}};  // two fluid lattice particles
  {
    const FieldView rho = particles.field(fields::density);
    const FieldView rhoPrev = particles.field("density at the previous step");
    const ConstFieldView kind = std::as_const(particles).field(fields::kind);
    for (int i = 0; i < particles.numOwned(); ++i)
      if (outside.count(particles.id(i))) {
        TEST_EQUALITY_CONST(kind(i), static_cast<double>(ParticleKind::Fluid));
        rho(i) = rhoPrev(i) = outside.at(particles.id(i)) * 1000.0;
      }
  }
  std::ostringstream log;
  sim.run(log);
  int found = 0;
  for (int i = 0; i < particles.numOwned(); ++i) found += outside.count(particles.id(i)) > 0;
  int foundAll = 0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, found, Teuchos::outArg(foundAll));
  out << before << " particles before, " << particles.numGlobal() << " after 2 steps; removed "
      << sim.domain().counters().removed << "\n";
  TEST_EQUALITY(particles.numGlobal(), before - 2);
  TEST_EQUALITY(foundAll, 0);
  TEST_EQUALITY(sim.domain().counters().removed, static_cast<GlobalId>(2));
  if (comm->getRank() == 0) {
    std::ifstream summary(directory + "/summary.json");
    const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
    TEST_ASSERT(text.find("\"particles excluded by density\": 2") != std::string::npos);
  }
}

}  // namespace
