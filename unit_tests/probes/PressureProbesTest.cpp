// Pressure sensors in still water read the hydrostatic pressure at their
// measuring point; a sensor out of the water reads 0; wall particles never
// enter a reading.
//
// Tolerance: the Shepard interpolation reproduces constants exactly and a
// linear field up to the first moment of the kernel weights about the
// measuring point, which vanishes on a lattice when the point is a centre of
// symmetry of it (a lattice site or a cell centre in every axis) and is a
// small fraction of dx otherwise. 0.5% of the reading covers both by far; the
// measured errors are printed.
#include <cmath>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "ProbesTestSupport.hpp"
#include "core/Kernel.hpp"
#include "probes/PressureProbes.hpp"

namespace {
using namespace nami;
using testing::gravity;
using testing::waterDensity;

constexpr double relativeTolerance = 5.0e-3;

template <int Dim>
PressureSensor<Dim> sensor(const char* name, const Point<Dim>& position, const Point<Dim>& normal, double offset)
{
  PressureSensor<Dim> s;
  s.name = name;
  s.position = position;
  s.normal = normal;
  s.offset = offset;
  return s;
}

// Reading of each sensor against rho g (surface - height of its measuring point).
template <int Dim>
void checkHydrostatic(const std::vector<double>& measured, const std::vector<PressureSensor<Dim>>& sensors,
                      double surface, Teuchos::FancyOStream& out, bool& success)
{
  for (std::size_t s = 0; s < sensors.size(); ++s) {
    const double z = sensors[s].measurementPoint()[Dim - 1];
    const double exact = waterDensity * gravity * (surface - z);
    out << sensors[s].name << ": " << measured[s] << " Pa, exact " << exact << " Pa, relative error "
        << std::abs(measured[s] - exact) / exact << "\n";
    TEST_COMPARE(std::abs(measured[s] - exact), <=, relativeTolerance * exact);
  }
}
}  // namespace

TEUCHOS_UNIT_TEST(PressureProbes, Hydrostatic2D)
{
  const double dx = 0.01, surface = 0.5;
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto particles = testing::makeStillWater<2>(comm, {{{0.0, 0.0}, {1.0, surface}}}, dx);
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);

  // The normal is normalised, so it may be given at any length; "off-lattice"
  // measures at a point of no lattice symmetry.
  const std::vector<PressureSensor<2>> wet = {
      sensor<2>("floor", {0.5, 0.0}, {0.0, 1.0}, 0.2),
      sensor<2>("side", {1.0, 0.25}, {-3.0, 0.0}, 0.1),
      sensor<2>("off-lattice", {0.5031, 0.0}, {0.0, 1.0}, 0.2037),
  };
  const PressureProbes<2> probes(wet);
  TEST_FLOATING_EQUALITY(probes.sensors()[1].normal[0], -1.0, 1e-15);
  checkHydrostatic<2>(probes.measure(*particles, kernel), probes.sensors(), surface, out, success);

  // Dry above the surface; half a spacing above the floor the support reaches
  // into the wall, whose particles must not count: the Shepard reading is then
  // a weighted mean of the fluid pressures within the support.
  const PressureProbes<2> edge(
      {sensor<2>("dry", {0.5, surface}, {0.0, 1.0}, 0.2), sensor<2>("near-wall", {0.5, 0.0}, {0.0, 1.0}, 0.5 * dx)});
  const auto p = edge.measure(*particles, kernel);
  out << "dry: " << p[0] << " Pa, near-wall: " << p[1] << " Pa\n";
  TEST_EQUALITY_CONST(p[0], 0.0);
  TEST_COMPARE(p[1], <=, waterDensity * gravity * surface);
  TEST_COMPARE(p[1], >=, waterDensity * gravity * (surface - 0.5 * dx - kernel.support()));
}

TEUCHOS_UNIT_TEST(PressureProbes, Hydrostatic3D)
{
  const double dx = 0.04, surface = 0.48;
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto particles = testing::makeStillWater<3>(comm, {{{0.0, 0.0, 0.0}, {0.6, 0.6, surface}}}, dx);
  const Kernel<3> kernel(KernelType::WendlandC2, 1.3 * dx);

  const PressureProbes<3> probes({
      sensor<3>("floor", {0.3, 0.3, 0.0}, {0.0, 0.0, 1.0}, 0.2),
      sensor<3>("side", {0.0, 0.3, 0.24}, {1.0, 0.0, 0.0}, 0.2),
      sensor<3>("off-lattice", {0.3113, 0.2871, 0.0}, {0.0, 0.0, 1.0}, 0.2137),
  });
  checkHydrostatic<3>(probes.measure(*particles, kernel), probes.sensors(), surface, out, success);

  const PressureProbes<3> dry({sensor<3>("dry", {0.3, 0.3, surface}, {0.0, 0.0, 1.0}, 0.2)});
  TEST_EQUALITY_CONST(dry.measure(*particles, kernel)[0], 0.0);
}

TEUCHOS_UNIT_TEST(PressureProbes, RejectsZeroNormal)
{
  TEST_THROW(PressureProbes<2>({sensor<2>("bad", {0.0, 0.0}, {0.0, 0.0}, 0.1)}), std::invalid_argument);
}
