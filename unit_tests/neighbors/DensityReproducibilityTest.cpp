// A summation density over a lattice block is identical to the bit at any
// rank count: the distributed result is compared with the same pipeline run
// on rank 0 alone (a one-rank sub-communicator), particle by particle. Also
// in a periodic box, where on a lattice every particle, at the faces too,
// must read the infinite lattice's density (latticeSum, summed apart).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <mpi.h>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "NeighborsTestSupport.hpp"
#include "core/Kernel.hpp"
#include "core/RawMpi.hpp"
#include "operators/SummationDensity.hpp"

namespace {
using namespace nami;

// Density of every particle, indexed by ID, on the given communicator's rank 0.
template <int Dim>
double spacing()
{
  return Dim == 2 ? 0.01 : 0.04;
}

template <int Dim>
Kernel<Dim> testKernel()
{
  return Kernel<Dim>(KernelType::WendlandC2, 1.3 * spacing<Dim>());
}

template <int Dim>
std::vector<double> densityById(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, double jitter,
                                const std::string& periodicAxes, GlobalId& total)
{
  const double dx = spacing<Dim>();
  const Kernel<Dim> kernel = testKernel<Dim>();
  auto particles = testing::makeBlock<Dim>(comm, dx, jitter);
  ParticleDomain<Dim> domain(*particles, testing::periodicDomain<Dim>(kernel.support(), 0.1 * dx, periodicAxes));
  domain.rebuild();
  computeSummationDensity(*particles, domain.neighbors(), kernel);
  total = particles->numGlobal();
  std::vector<double> mine(total, 0.0), all(total, 0.0);
  const ConstFieldView rho = std::as_const(*particles).field(fields::density);
  for (int i = 0; i < particles->numOwned(); ++i) mine[particles->id(i)] = rho(i);
  // Each ID is owned once and the rest are zeros, so the sum is an exact gather.
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, static_cast<int>(total), mine.data(), all.data());
  return all;
}

template <int Dim>
void checkBitwise(double jitter, const std::string& periodicAxes, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  GlobalId total = 0, totalSerial = 0;
  const auto distributed = densityById<Dim>(comm, jitter, periodicAxes, total);

  auto alone = comm->split(comm->getRank() == 0 ? 0 : 1, comm->getRank());
  std::vector<double> serial(total, 0.0);
  if (comm->getRank() == 0) serial = densityById<Dim>(alone, jitter, periodicAxes, totalSerial);
  Teuchos::broadcast(*comm, 0, static_cast<int>(total), serial.data());

  int differ = 0;
  for (GlobalId id = 0; id < total; ++id)
    if (std::memcmp(&distributed[id], &serial[id], sizeof(double)) != 0) ++differ;
  out << "ranks " << comm->getSize() << ", particles " << total << ", densities differing from 1 rank: " << differ
      << "\n";
  TEST_EQUALITY_CONST(differ, 0);
  TEST_COMPARE(distributed[total / 2], >, 0.0);
}

// The periodic unit lattice: every particle's density against the infinite
// lattice's, 1000 latticeSum (the mass is 1000 dx^Dim), within round-off.
template <int Dim>
void checkPeriodicLattice(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  GlobalId total = 0;
  const std::string allAxes = Dim == 2 ? "XY" : "XYZ";
  const auto density = densityById<Dim>(comm, 0.0, allAxes, total);
  const double expected = 1000.0 * latticeSum(testKernel<Dim>(), spacing<Dim>());
  const double support = testKernel<Dim>().support();
  const auto cells = static_cast<GlobalId>(std::llround(1.0 / spacing<Dim>()));
  double worst = 0.0, worstAtFaces = 0.0;
  GlobalId atFaces = 0;
  for (GlobalId id = 0; id < total; ++id) {
    const double error = std::abs(density[id] - expected) / expected;
    bool nearFace = false;
    for (GlobalId rest = id, a = 0; a < Dim; ++a, rest /= cells) {
      const double x = (static_cast<double>(rest % cells) + 0.5) * spacing<Dim>();
      nearFace = nearFace || x < support || x > 1.0 - support;
    }
    worst = std::max(worst, error);
    if (nearFace) {
      ++atFaces;
      worstAtFaces = std::max(worstAtFaces, error);
    }
  }
  out << "ranks " << comm->getSize() << ", particles " << total << " (" << atFaces << " within a support of a face)"
      << ", infinite-lattice density " << expected << ", largest relative deviation " << worst << " (at the faces "
      << worstAtFaces << ")\n";
  TEST_EQUALITY(total, static_cast<GlobalId>(std::llround(std::pow(cells, Dim))));
  TEST_COMPARE(atFaces, >, 0);
  TEST_COMPARE(worst, <=, 1e-12);
}
}  // namespace

TEUCHOS_UNIT_TEST(SummationDensity, BitwiseAcrossRankCountsLattice2D)
{
  checkBitwise<2>(0.0, "", out, success);
}
TEUCHOS_UNIT_TEST(SummationDensity, BitwiseAcrossRankCountsCloud2D)
{
  checkBitwise<2>(0.4, "", out, success);
}
TEUCHOS_UNIT_TEST(SummationDensity, BitwiseAcrossRankCountsLattice3D)
{
  checkBitwise<3>(0.0, "", out, success);
}
TEUCHOS_UNIT_TEST(SummationDensity, PeriodicBitwiseAcrossRankCountsLattice2D)
{
  checkBitwise<2>(0.0, "XY", out, success);
}
TEUCHOS_UNIT_TEST(SummationDensity, PeriodicBitwiseAcrossRankCountsCloud2D)
{
  checkBitwise<2>(0.4, "XY", out, success);
}
TEUCHOS_UNIT_TEST(SummationDensity, PeriodicXBitwiseAcrossRankCountsCloud2D)
{
  checkBitwise<2>(0.4, "X", out, success);
}
TEUCHOS_UNIT_TEST(SummationDensity, PeriodicBitwiseAcrossRankCountsCloud3D)
{
  checkBitwise<3>(0.4, "XYZ", out, success);
}
TEUCHOS_UNIT_TEST(SummationDensity, PeriodicLatticeIsInfiniteLattice2D)
{
  checkPeriodicLattice<2>(out, success);
}
TEUCHOS_UNIT_TEST(SummationDensity, PeriodicLatticeIsInfiniteLattice3D)
{
  checkPeriodicLattice<3>(out, success);
}
