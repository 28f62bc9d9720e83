// Water-level gauges in still water read the depth of the water column under
// them.
//
// Tolerance dx/2: the top row of particles sits dx/2 below the nominal
// surface of its lattice block, and the fluid-only colour function falls
// through 1/2 between that row and the nominal surface (at the nominal
// surface for a continuous half-space), so the reading is within dx/2 of it.
// The measured errors are printed.
#include <cmath>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "ProbesTestSupport.hpp"
#include "core/Kernel.hpp"
#include "probes/WaterLevelGauges.hpp"

namespace {
using namespace nami;

template <int Dim>
WaterLevelGauge<Dim> gauge(const char* name, const std::array<double, Dim - 1>& horizontal, double bottom, double top)
{
  WaterLevelGauge<Dim> g;
  g.name = name;
  g.horizontal = horizontal;
  g.bottom = bottom;
  g.top = top;
  return g;
}

void checkDepths(const std::vector<double>& measured, const std::vector<double>& exact, double tolerance,
                 Teuchos::FancyOStream& out, bool& success)
{
  TEST_EQUALITY(measured.size(), exact.size());
  for (std::size_t g = 0; g < exact.size() && g < measured.size(); ++g) {
    out << "gauge " << g << ": depth " << measured[g] << ", exact " << exact[g] << ", error " << measured[g] - exact[g]
        << "\n";
    TEST_COMPARE(std::abs(measured[g] - exact[g]), <=, tolerance);
  }
}
}  // namespace

TEUCHOS_UNIT_TEST(WaterLevelGauges, Block2D)
{
  const double dx = 0.01;
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto particles = testing::makeStillWater<2>(comm, {{{0.0, 0.0}, {1.0, 0.5}}}, dx);
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  // From the floor; from inside the wall (walls do not count, so the depth
  // grows by the distance below the floor); off the block (dry).
  const WaterLevelGauges<2> gauges({gauge<2>("middle", {0.5}, 0.0, 1.0), gauge<2>("from-wall", {0.3}, -0.02, 1.0),
                                    gauge<2>("outside", {1.5}, 0.0, 1.0)});
  checkDepths(gauges.measure(*particles, kernel), {0.5, 0.52, 0.0}, 0.5 * dx, out, success);
}

TEUCHOS_UNIT_TEST(WaterLevelGauges, Step2D)
{
  const double dx = 0.01;
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto particles = testing::makeStillWater<2>(comm, {{{0.0, 0.0}, {0.5, 0.3}}, {{0.5, 0.0}, {1.0, 0.6}}}, dx);
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  const WaterLevelGauges<2> gauges({gauge<2>("low", {0.25}, 0.0, 1.0), gauge<2>("high", {0.75}, 0.0, 1.0)});
  checkDepths(gauges.measure(*particles, kernel), {0.3, 0.6}, 0.5 * dx, out, success);
}

TEUCHOS_UNIT_TEST(WaterLevelGauges, SplashAboveTheWaterIsNotLevel2D)
{
  // A sheet four particles thick, 0.3 above the water, as splash falling
  // through the line: the gauge reads the water column, not the sheet (the
  // highest wet point would be 0.84).
  const double dx = 0.01;
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto particles = testing::makeStillWater<2>(comm, {{{0.0, 0.0}, {1.0, 0.5}}, {{0.4, 0.8}, {0.6, 0.84}}}, dx);
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  const WaterLevelGauges<2> gauges({gauge<2>("under-sheet", {0.5}, 0.0, 1.0), gauge<2>("beside", {0.8}, 0.0, 1.0)});
  checkDepths(gauges.measure(*particles, kernel), {0.5, 0.5}, 0.5 * dx, out, success);
}

TEUCHOS_UNIT_TEST(WaterLevelGauges, Block3D)
{
  const double dx = 0.04;
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto particles = testing::makeStillWater<3>(comm, {{{0.0, 0.0, 0.0}, {0.6, 0.6, 0.48}}}, dx);
  const Kernel<3> kernel(KernelType::WendlandC2, 1.3 * dx);
  const WaterLevelGauges<3> gauges({gauge<3>("middle", {0.3, 0.3}, 0.0, 1.0), gauge<3>("off", {0.217, 0.4}, 0.0, 1.0)});
  checkDepths(gauges.measure(*particles, kernel), {0.48, 0.48}, 0.5 * dx, out, success);
}

TEUCHOS_UNIT_TEST(WaterLevelGauges, RejectsEmptyRange)
{
  TEST_THROW(WaterLevelGauges<2>({gauge<2>("bad", {0.0}, 1.0, 1.0)}), std::invalid_argument);
}
