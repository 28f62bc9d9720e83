// Migration after random displacements: every ID present exactly once, each
// particle carries its own field values, the owner of a particle is the owner
// of its cell, and particles pushed out of the domain are removed and counted.
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "NeighborsTestSupport.hpp"

namespace {
using namespace nami;

bool leavesDomain(GlobalId id)
{
  return id % 97 == 5;
}

template <int Dim>
void checkMigration(PartitionMethod method, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = Dim == 2 ? 0.02 : 0.05;
  auto particles = testing::makeBlock<Dim>(comm, dx, 0.3);
  const GlobalId total = particles->numGlobal();
  auto settings = testing::unitDomain<Dim>(2.6 * dx, 0.2 * dx, method);
  settings.lower.fill(-0.5);  // wide enough that the random walk below never leaves it
  settings.upper.fill(1.5);
  ParticleDomain<Dim> domain(*particles, settings);
  domain.rebuild();

  particles->addField("tag");
  FieldView tag = particles->field("tag");
  FieldView x = particles->field(fields::position);
  for (int i = 0; i < particles->numOwned(); ++i) tag(i) = 0.5 * static_cast<double>(particles->id(i));

  // Three rounds of displacements of up to 4 dx, then one that pushes some out.
  for (int round = 0; round < 3; ++round) {
    x = particles->field(fields::position);
    for (int i = 0; i < particles->numOwned(); ++i)
      for (int a = 0; a < Dim; ++a)
        x(i, a) += 4.0 * dx * (2.0 * testing::hashToUnit(particles->id(i) * 64 + round * 8 + a) - 1.0) * 0.25;
    domain.rebuild();
  }
  x = particles->field(fields::position);
  GlobalId expectRemoved = 0;
  for (GlobalId id = 0; id < total; ++id) expectRemoved += leavesDomain(id);
  for (int i = 0; i < particles->numOwned(); ++i)
    if (leavesDomain(particles->id(i))) x(i, 0) = 5.0;
  domain.rebuild();

  TEST_EQUALITY(domain.counters().removed, expectRemoved);
  TEST_EQUALITY(particles->numGlobal(), total - expectRemoved);

  // Each remaining ID exactly once: count per ID over all ranks.
  std::vector<int> seen(total, 0), seenAll(total, 0);
  tag = particles->field("tag");
  x = particles->field(fields::position);
  int wrongTag = 0, wrongOwner = 0;
  double tagSum = 0.0;
  for (int i = 0; i < particles->numOwned(); ++i) {
    const GlobalId id = particles->id(i);
    ++seen[id];
    tagSum += tag(i);
    if (tag(i) != 0.5 * static_cast<double>(id)) ++wrongTag;
    Point<Dim> p;
    for (int a = 0; a < Dim; ++a) p[a] = x(i, a);
    if (domain.ownership().ownerOf(domain.grid().cellOf(p)) != comm->getRank()) ++wrongOwner;
  }
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, static_cast<int>(total), seen.data(), seenAll.data());
  int duplicates = 0, missing = 0;
  double expectTagSum = 0.0;
  for (GlobalId id = 0; id < total; ++id) {
    const int want = leavesDomain(id) ? 0 : 1;
    if (want) expectTagSum += 0.5 * static_cast<double>(id);
    if (seenAll[id] > want) ++duplicates;
    if (seenAll[id] < want) ++missing;
  }
  double tagSumAll = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, tagSum, Teuchos::outArg(tagSumAll));
  out << "ranks " << comm->getSize() << ", total " << total << ", removed " << domain.counters().removed
      << ", rebuilds " << domain.counters().rebuilds << ", repartitions " << domain.counters().repartitions
      << ", imbalance " << domain.imbalance() << "\n";
  TEST_EQUALITY_CONST(duplicates, 0);
  TEST_EQUALITY_CONST(missing, 0);
  TEST_EQUALITY_CONST(wrongTag, 0);
  TEST_EQUALITY_CONST(wrongOwner, 0);
  TEST_FLOATING_EQUALITY(tagSumAll, expectTagSum, 1e-12);
}
}  // namespace

TEUCHOS_UNIT_TEST(Migration, RandomDisplacementsBisection2D)
{
  checkMigration<2>(PartitionMethod::Bisection, out, success);
}
TEUCHOS_UNIT_TEST(Migration, RandomDisplacementsBisection3D)
{
  checkMigration<3>(PartitionMethod::Bisection, out, success);
}
TEUCHOS_UNIT_TEST(Migration, RandomDisplacementsMetis2D)
{
  checkMigration<2>(PartitionMethod::Metis, out, success);
}
TEUCHOS_UNIT_TEST(Migration, RandomDisplacementsRcb2D)
{
  checkMigration<2>(PartitionMethod::Rcb, out, success);
}
TEUCHOS_UNIT_TEST(Migration, RandomDisplacementsMetis3D)
{
  checkMigration<3>(PartitionMethod::Metis, out, success);
}
TEUCHOS_UNIT_TEST(Migration, RandomDisplacementsRcb3D)
{
  checkMigration<3>(PartitionMethod::Rcb, out, success);
}

namespace {
// Crowding every particle into one corner unbalances the ranks; the rebuild
// measures max/mean owned particles and repartitions past the threshold.
// The corner is 0.5 wide: in 3D that is 4^3 cells, of which the 8 ranks need
// several each for a partition by cells to come within the threshold (at
// 0.3, 3^3 cells of up to 729 particles, no split of 27 cells is balanced).
template <int Dim>
void checkRepartitionOnImbalance(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = Dim == 2 ? 0.02 : 0.05;
  auto particles = testing::makeBlock<Dim>(comm, dx, 0.0);
  auto settings = testing::unitDomain<Dim>(2.6 * dx, 0.0);
  settings.imbalanceThreshold = 1.2;
  ParticleDomain<Dim> domain(*particles, settings);
  domain.rebuild();
  const int before = domain.counters().repartitions;
  FieldView x = particles->field(fields::position);
  for (int i = 0; i < particles->numOwned(); ++i)
    for (int a = 0; a < Dim; ++a) x(i, a) *= 0.5;  // into [0, 0.5]^Dim
  domain.rebuild();
  out << "ranks " << comm->getSize() << ": repartitions " << before << " -> " << domain.counters().repartitions
      << ", imbalance after " << domain.imbalance() << "\n";
  if (comm->getSize() > 1) {
    TEST_EQUALITY(domain.counters().repartitions, before + 1);
    TEST_COMPARE(domain.imbalance(), <=, settings.imbalanceThreshold);
  } else {
    TEST_EQUALITY(domain.counters().repartitions, before);  // one rank never repartitions
  }
}
}  // namespace

TEUCHOS_UNIT_TEST(Migration, RepartitionsPastThreshold2D)
{
  checkRepartitionOnImbalance<2>(out, success);
}
TEUCHOS_UNIT_TEST(Migration, RepartitionsPastThreshold3D)
{
  checkRepartitionOnImbalance<3>(out, success);
}

namespace {
// Hysteresis: with the threshold at 1, a rule against the threshold alone
// would repartition at every rebuild wherever the cells cannot split the work
// exactly (3 and 8 ranks here); measured against the balance the partition
// reached, rebuilds without motion keep the first partition.
template <int Dim>
void checkNoRepartitionWithoutMotion(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = Dim == 2 ? 0.02 : 0.05;
  auto particles = testing::makeBlock<Dim>(comm, dx, 0.3);
  auto settings = testing::unitDomain<Dim>(2.6 * dx, 0.2 * dx);
  settings.imbalanceThreshold = 1.0;
  ParticleDomain<Dim> domain(*particles, settings);
  for (int k = 0; k < 4; ++k) domain.rebuild();
  out << "ranks " << comm->getSize() << ": imbalance " << domain.imbalance() << ", repartitions "
      << domain.counters().repartitions << " in " << domain.counters().rebuilds << " rebuilds\n";
  TEST_EQUALITY_CONST(domain.counters().repartitions, 1);
}
}  // namespace

TEUCHOS_UNIT_TEST(Migration, NoRepartitionWithoutMotion2D)
{
  checkNoRepartitionWithoutMotion<2>(out, success);
}
TEUCHOS_UNIT_TEST(Migration, NoRepartitionWithoutMotion3D)
{
  checkNoRepartitionWithoutMotion<3>(out, success);
}
