// Probe readings are identical to the bit at any rank count: the readings on
// the test's communicator are compared with those on rank 0 alone (a one-rank
// sub-communicator), over a random cloud whose partition and local order
// differ between the two.
#include <cstring>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "ProbesTestSupport.hpp"
#include "core/Kernel.hpp"
#include "probes/PressureProbes.hpp"
#include "probes/WaterLevelGauges.hpp"

namespace {
using namespace nami;

// Sensors and gauges at random places over the cloud [0, extent]^Dim, some
// of them near its edges or beyond, then every pressure followed by every depth.
template <int Dim>
std::vector<double> readings(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const std::array<int, Dim>& cells,
                             double dx)
{
  auto particles = testing::makeRandomCloud<Dim>(comm, cells, dx);
  const Kernel<Dim> kernel(KernelType::WendlandC2, 1.3 * dx);
  std::vector<PressureSensor<Dim>> sensors(12);
  std::vector<WaterLevelGauge<Dim>> gauges(6);
  for (std::size_t s = 0; s < sensors.size(); ++s) {
    for (int a = 0; a < Dim; ++a) {
      sensors[s].position[a] = (1.2 * testing::hashToUnit(1000 + 16 * s + a) - 0.1) * cells[a] * dx;
      sensors[s].normal[a] = 2.0 * testing::hashToUnit(1000 + 16 * s + 8 + a) - 1.0;
    }
    sensors[s].offset = 3.0 * dx * testing::hashToUnit(1000 + 16 * s + 15);
  }
  for (std::size_t g = 0; g < gauges.size(); ++g) {
    for (int a = 0; a < Dim - 1; ++a) gauges[g].horizontal[a] = testing::hashToUnit(2000 + 8 * g + a) * cells[a] * dx;
    gauges[g].bottom = -0.1 + 0.2 * cells[Dim - 1] * dx * testing::hashToUnit(2000 + 8 * g + 6);
    gauges[g].top = 1.2 * cells[Dim - 1] * dx;
  }
  std::vector<double> values = PressureProbes<Dim>(sensors).measure(*particles, kernel);
  const std::vector<double> depths = WaterLevelGauges<Dim>(gauges).measure(*particles, kernel);
  values.insert(values.end(), depths.begin(), depths.end());
  return values;
}

template <int Dim>
void checkBitwise(const std::array<int, Dim>& cells, double dx, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const auto distributed = readings<Dim>(comm, cells, dx);

  auto alone = comm->split(comm->getRank() == 0 ? 0 : 1, comm->getRank());
  std::vector<double> serial(distributed.size(), 0.0);
  if (comm->getRank() == 0) serial = readings<Dim>(alone, cells, dx);
  Teuchos::broadcast(*comm, 0, static_cast<int>(serial.size()), serial.data());

  // Every rank holds the readings, so every rank compares them.
  int differ = 0, nonzero = 0;
  for (std::size_t k = 0; k < serial.size(); ++k) {
    if (std::memcmp(&distributed[k], &serial[k], sizeof(double)) != 0) ++differ;
    if (serial[k] != 0.0) ++nonzero;
  }
  out << "ranks " << comm->getSize() << ", readings " << serial.size() << " (" << nonzero
      << " nonzero), differing from 1 rank: " << differ << "\n";
  TEST_EQUALITY_CONST(differ, 0);
  TEST_COMPARE(nonzero, >=, static_cast<int>(serial.size()) / 2);
}
}  // namespace

TEUCHOS_UNIT_TEST(Probes, BitwiseAcrossRankCounts2D)
{
  checkBitwise<2>({100, 50}, 0.01, out, success);
}
TEUCHOS_UNIT_TEST(Probes, BitwiseAcrossRankCounts3D)
{
  checkBitwise<3>({15, 15, 12}, 0.04, out, success);
}
