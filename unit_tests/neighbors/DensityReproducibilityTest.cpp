// A summation density over a lattice block is identical to the bit at any
// rank count: the distributed result is compared with the same pipeline run
// on rank 0 alone (a one-rank sub-communicator), particle by particle.
#include <cstring>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>
#include <mpi.h>

#include "NeighborsTestSupport.hpp"
#include "core/Kernel.hpp"
#include "core/RawMpi.hpp"
#include "operators/SummationDensity.hpp"

namespace {
using namespace nami;

// Density of every particle, indexed by ID, on the given communicator's rank 0.
template <int Dim>
std::vector<double> densityById(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, double jitter, GlobalId& total)
{
  const double dx = Dim == 2 ? 0.01 : 0.04;
  const Kernel<Dim> kernel(KernelType::WendlandC2, 1.3 * dx);
  auto particles = testing::makeBlock<Dim>(comm, dx, jitter);
  ParticleDomain<Dim> domain(*particles, testing::unitDomain<Dim>(kernel.support(), 0.1 * dx));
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
void checkBitwise(double jitter, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  GlobalId total = 0, totalSerial = 0;
  const auto distributed = densityById<Dim>(comm, jitter, total);

  auto alone = comm->split(comm->getRank() == 0 ? 0 : 1, comm->getRank());
  std::vector<double> serial(total, 0.0);
  if (comm->getRank() == 0) serial = densityById<Dim>(alone, jitter, totalSerial);
  Teuchos::broadcast(*comm, 0, static_cast<int>(total), serial.data());

  int differ = 0;
  for (GlobalId id = 0; id < total; ++id)
    if (std::memcmp(&distributed[id], &serial[id], sizeof(double)) != 0) ++differ;
  out << "ranks " << comm->getSize() << ", particles " << total << ", densities differing from 1 rank: " << differ
      << "\n";
  TEST_EQUALITY_CONST(differ, 0);
  TEST_COMPARE(distributed[total / 2], >, 0.0);
}
}  // namespace

TEUCHOS_UNIT_TEST(SummationDensity, BitwiseAcrossRankCountsLattice2D) { checkBitwise<2>(0.0, out, success); }
TEUCHOS_UNIT_TEST(SummationDensity, BitwiseAcrossRankCountsCloud2D) { checkBitwise<2>(0.4, out, success); }
TEUCHOS_UNIT_TEST(SummationDensity, BitwiseAcrossRankCountsLattice3D) { checkBitwise<3>(0.0, out, success); }
