// The partition balances work, not particle counts: a block whose left half
// is fluid and right half wall, with walls weighing 1/4 of a fluid particle,
// is split so that each rank's fluid + wall/4 is within the imbalance
// threshold of the mean. Counting particles instead would give one rank all
// the fluid at 2 ranks (weighted max/mean 1.6). imbalance() is checked
// against the same measure summed here, at 1, 2, 3 and 8 ranks.
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "NeighborsTestSupport.hpp"

namespace {
using namespace nami;

template <int Dim>
void checkWorkBalance(PartitionMethod method, double boundaryWeight, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = Dim == 2 ? 0.02 : 0.05;
  Point<Dim> lo, mid, hi;
  lo.fill(0.0);
  hi.fill(1.0);
  mid = hi;
  mid[0] = 0.5;
  Point<Dim> wallLo = lo;
  wallLo[0] = 0.5;
  auto particles = buildParticles<Dim>(
      comm, {LatticeBox<Dim>(lo, mid, dx, ParticleKind::Fluid), LatticeBox<Dim>(wallLo, hi, dx, ParticleKind::Wall)},
      1000.0);
  auto settings = testing::unitDomain<Dim>(2.6 * dx, 0.2 * dx, method);
  settings.boundaryWeight = boundaryWeight;
  ParticleDomain<Dim> domain(*particles, settings);
  domain.rebuild();

  const ConstFieldView kind = std::as_const(*particles).field(fields::kind);
  double mine = 0.0;
  for (int i = 0; i < particles->numOwned(); ++i)
    mine += kind(i) == static_cast<double>(ParticleKind::Fluid) ? 1.0 : boundaryWeight;
  double largest = 0.0, total = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, mine, Teuchos::outArg(largest));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, mine, Teuchos::outArg(total));
  const double measured = largest * comm->getSize() / total;
  out << "ranks " << comm->getSize() << ", boundary weight " << boundaryWeight << ", work max/mean " << measured
      << ", imbalance() " << domain.imbalance() << "\n";
  TEST_FLOATING_EQUALITY(domain.imbalance(), measured, 1e-12);
  // The threshold a rebuild repartitions at (ParticleDomain.hpp), 1.1 by default.
  TEST_COMPARE(measured, <=, settings.imbalanceThreshold);
}

TEUCHOS_UNIT_TEST(WorkBalance, QuarterWeightWallsBisection2D)
{
  checkWorkBalance<2>(PartitionMethod::Bisection, 0.25, out, success);
}
TEUCHOS_UNIT_TEST(WorkBalance, QuarterWeightWallsBisection3D)
{
  checkWorkBalance<3>(PartitionMethod::Bisection, 0.25, out, success);
}
TEUCHOS_UNIT_TEST(WorkBalance, QuarterWeightWallsMetis2D)
{
  checkWorkBalance<2>(PartitionMethod::Metis, 0.25, out, success);
}
TEUCHOS_UNIT_TEST(WorkBalance, QuarterWeightWallsRcb2D)
{
  checkWorkBalance<2>(PartitionMethod::Rcb, 0.25, out, success);
}
TEUCHOS_UNIT_TEST(WorkBalance, QuarterWeightWallsMetis3D)
{
  checkWorkBalance<3>(PartitionMethod::Metis, 0.25, out, success);
}
TEUCHOS_UNIT_TEST(WorkBalance, CountsWithUnitWeight2D)
{
  checkWorkBalance<2>(PartitionMethod::Metis, 1.0, out, success);
}

}  // namespace
