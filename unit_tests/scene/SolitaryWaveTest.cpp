// The solitary-wave initial state of a Tank (scene/SolitaryWave.hpp), as a
// run starts it: the fluid fills the lattice nodes below d + eta(x), the
// velocity is eta sqrt(g/d) along the direction of travel, and the
// hydrostatic pressure is taken below the raised surface. The reference eta
// is written here from H (1 - tanh^2), apart from the scene's sech^2.
//
// Tolerances: the top node of a lattice column lies within one spacing below
// the surface (nodes strictly below it are filled), so its top, z + dx/2,
// is within dx/2 of the surface; velocity and pressure are evaluated by a
// formula at the particle's position, so they agree to round-off (1e-12).
#include <cmath>
#include <map>
#include <string>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "SceneTestSupport.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace {
using namespace nami;
using testing::numbers;

constexpr double dx = 0.005, depth = 0.1, height = 0.02, crest = 0.5, g = 9.81, rho0 = 1000.0;

double etaReference(double x)
{
  const double t = std::tanh(std::sqrt(3.0 * height / (4.0 * depth)) * (x - crest) / depth);
  return height * (1.0 - t * t);
}

Teuchos::ParameterList waveScene(double waveDepth, int direction)
{
  Teuchos::ParameterList scene("Scene");
  scene.set("Particle Spacing", dx);
  scene.sublist("Tank").set("Inner Lower Corner", numbers({0.0, 0.0}));
  scene.sublist("Tank").set("Inner Upper Corner", numbers({2.0, 0.3}));
  scene.sublist("Water Column").set("Lower Corner", numbers({0.0, 0.0}));
  scene.sublist("Water Column").set("Upper Corner", numbers({2.0, depth}));
  auto& wave = scene.sublist("Solitary Wave");
  wave.set("Enabled", true);
  wave.set("Height", height);
  wave.set("Depth", waveDepth);
  wave.set("Crest Position", crest);
  wave.set("Direction", direction);
  return scene;
}
}  // namespace

TEUCHOS_UNIT_TEST(SolitaryWave, FillVelocityAndPressure)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Teuchos::ParameterList input("Nami");
  input.sublist("Scene").setParameters(waveScene(depth, -1));
  input.sublist("Domain").set("Lower Corner", numbers({-0.1, -0.1}));
  input.sublist("Domain").set("Upper Corner", numbers({2.1, 0.4}));
  input.sublist("Output").set("Snapshot Interval", 0.0);
  input.sublist("Output").set("Directory", "solitary_wave_np" + std::to_string(comm->getSize()));
  validateRunInput(input);
  Simulation<2> simulation(comm, input);
  const auto all = testing::gatherScene(simulation.particles());

  // Per lattice column: the fluid count and the top node.
  std::map<long, int> count;
  std::map<long, double> top;
  double worstVelocity = 0.0, worstPressure = 0.0;
  for (const auto& row : all.rows) {
    if (row.kind != static_cast<double>(ParticleKind::Fluid)) continue;
    const long column = std::lround(row.x[0] / dx - 0.5);
    ++count[column];
    top[column] = count[column] == 1 ? row.x[1] : std::max(top[column], row.x[1]);
    const double eta = etaReference(row.x[0]);
    worstVelocity = std::max(worstVelocity, std::abs(row.u[0] - (-eta * std::sqrt(g / depth))) + std::abs(row.u[1]));
    worstPressure = std::max(worstPressure, std::abs(row.p - rho0 * g * (depth + eta - row.x[1])));
  }
  long expectedTotal = 0, measuredTotal = 0;
  double worstSurface = 0.0;
  for (long i = 0; i < 400; ++i) {
    const double x = (static_cast<double>(i) + 0.5) * dx;
    const double surface = depth + etaReference(x);
    int nodes = 0;
    while ((nodes + 0.5) * dx < surface) ++nodes;
    expectedTotal += nodes;
    measuredTotal += count[i];
    TEST_EQUALITY(count[i], nodes);
    worstSurface = std::max(worstSurface, std::abs(top[i] + 0.5 * dx - surface));
  }
  out << "fluid particles " << measuredTotal << " (expected " << expectedTotal << "), worst |top - surface| "
      << worstSurface << " m, worst velocity error " << worstVelocity << " m/s, worst pressure error " << worstPressure
      << " Pa\n";
  TEST_EQUALITY(measuredTotal, expectedTotal);
  TEST_COMPARE(worstSurface, <=, 0.5 * dx);
  TEST_COMPARE(worstVelocity, <=, 1e-12 * height * std::sqrt(g / depth));
  TEST_COMPARE(worstPressure, <=, 1e-12 * rho0 * g * depth);
  // The crest column holds H/dx = 4 nodes more than the still water's 20.
  TEST_EQUALITY(count[100], 24);
}

TEUCHOS_UNIT_TEST(SolitaryWave, IdsDoNotDependOnTheRankCount)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const auto scene = waveScene(depth, 1);
  const auto here = testing::gatherScene(*testing::buildTestScene<2>(comm, scene));
  const auto alone = testing::gatherScene(*testing::buildTestScene<2>(testing::selfComm(comm), scene));
  TEST_EQUALITY(here.rows.size(), alone.rows.size());
  for (std::size_t k = 0; k < here.rows.size() && k < alone.rows.size(); ++k) {
    TEST_EQUALITY(here.rows[k].id, static_cast<GlobalId>(k));
    TEST_EQUALITY(here.rows[k].id, alone.rows[k].id);
    TEST_EQUALITY(here.rows[k].x[0], alone.rows[k].x[0]);
    TEST_EQUALITY(here.rows[k].x[1], alone.rows[k].x[1]);
  }
}

TEUCHOS_UNIT_TEST(SolitaryWave, BadInputNamesTheParameter)
{
  const std::string depthError = testing::inputErrorOf(waveScene(0.12, 1));
  out << depthError << "\n";
  TEST_ASSERT(depthError.find("'Nami/Scene/Solitary Wave/Depth' = 0.12") != std::string::npos);
  auto block = waveScene(depth, 1);
  block.set("Type", std::string("Block"));
  TEST_ASSERT(testing::inputErrorOf(block).find("'Nami/Scene/Solitary Wave/Enabled'") != std::string::npos);
  auto tall = waveScene(depth, 1);
  tall.sublist("Solitary Wave").set("Height", 0.25);
  TEST_ASSERT(testing::inputErrorOf(tall).find("'Nami/Scene/Solitary Wave/Height'") != std::string::npos);
  auto still = waveScene(depth, 1);
  still.sublist("Solitary Wave").set("Direction", 0);
  TEST_ASSERT(testing::inputErrorOf(still).find("'Nami/Scene/Solitary Wave/Direction'") != std::string::npos);
}
