// The neighbour list against a brute-force O(N^2) search, compared by
// persistent IDs, for a lattice and a random cloud, in 2D and 3D, at the
// test's rank count; and ghost values after a refresh. With periodic axes the
// brute force takes every pair's nearest image (a formula of its own), and
// the comparison is repeated after every particle drifted by a few spacings,
// many of them across a periodic face (wrapped, none removed). The compact
// storage (the domain's default) and the index storage must give the same
// rows in the same order; a wide support makes stencil runs of more than
// the 64 candidates one mask word holds. A released list, built again, has
// the rows it had.
#include <algorithm>
#include <map>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "NeighborsTestSupport.hpp"

namespace {
using namespace nami;

// Rows of the list that differ from the brute-force search, by IDs; counts the pairs found.
template <int Dim>
int mismatchingRows(const ParticleSet<Dim>& particles, const ParticleDomain<Dim>& domain, std::size_t& pairs)
{
  std::vector<GlobalId> allIds;
  std::vector<double> allX;
  testing::gatherAll(particles, allIds, allX);
  const auto& s = domain.settings();
  const double r2max = (s.support + s.skin) * (s.support + s.skin);
  const ConstFieldView x = particles.field(fields::position);
  const auto& list = domain.neighbors();
  int mismatches = list.numRows() == particles.numOwned() ? 0 : 1;
  pairs = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    std::vector<GlobalId> expected;
    for (std::size_t j = 0; j < allIds.size(); ++j) {
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double d = testing::nearestImageReference(s, a, x(i, a) - allX[j * Dim + a]);
        r2 += d * d;
      }
      if (r2 <= r2max && allIds[j] != particles.id(i)) expected.push_back(allIds[j]);
    }
    std::vector<GlobalId> found;
    list.forEachNeighbor(i, [&](int j) { found.push_back(particles.id(j)); });
    pairs += found.size();
    std::sort(expected.begin(), expected.end());
    std::sort(found.begin(), found.end());
    if (found != expected) ++mismatches;
  }
  return mismatches;
}

// Rows of the domain's list that differ, in content or order, from the same
// particles' list in index storage; the two storages' bytes.
template <int Dim>
int rowsDifferingFromIndexStorage(const ParticleSet<Dim>& particles, const ParticleDomain<Dim>& domain,
                                  std::size_t& compactBytes, std::size_t& indexBytes)
{
  const auto& compact = domain.neighbors();
  NeighborList<Dim> indices;
  indices.build(particles, domain.grid(), compact.radius(), NeighborStorage::Indices);
  compactBytes = compact.bytes();
  indexBytes = indices.bytes();
  int differing = indices.numRows() == compact.numRows() && indices.numPairs() == compact.numPairs() ? 0 : 1;
  for (int i = 0; i < compact.numRows(); ++i) {
    std::vector<int> a, b;
    compact.forEachNeighbor(i, [&](int j) { a.push_back(j); });
    indices.forEachNeighbor(i, [&](int j) { b.push_back(j); });
    if (a != b) ++differing;
  }
  return differing;
}

template <int Dim>
void checkAgainstBruteForce(double jitter, const std::string& periodicAxes, Teuchos::FancyOStream& out, bool& success,
                            double supportInSpacings = 2.6)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = Dim == 2 ? 0.025 : 0.08;
  const double support = supportInSpacings * dx, skin = 0.3 * dx;
  auto particles = testing::makeBlock<Dim>(comm, dx, jitter);
  const GlobalId total = particles->numGlobal();
  ParticleDomain<Dim> domain(*particles, testing::periodicDomain<Dim>(support, skin, periodicAxes));
  domain.rebuild();
  std::size_t pairs = 0;
  int mismatches = mismatchingRows(*particles, domain, pairs);
  out << "ranks " << comm->getSize() << ", periodic '" << periodicAxes << "', owned " << particles->numOwned()
      << ", ghosts " << particles->numGhosts() << ", pairs " << pairs << ", mismatching rows " << mismatches << "\n";
  TEST_EQUALITY_CONST(mismatches, 0);
  TEST_COMPARE(pairs, >, 0u);
  std::size_t compactBytes = 0, indexBytes = 0;
  const int differing = rowsDifferingFromIndexStorage(*particles, domain, compactBytes, indexBytes);
  out << "rows differing between the storages " << differing << ", bytes compact " << compactBytes << ", indices "
      << indexBytes << "\n";
  TEST_EQUALITY_CONST(differing, 0);
  // The compact rows hold a bit per candidate where the index rows hold 32
  // per neighbour, and the 3D stencil has under 4 candidates per neighbour.
  // (Not on periodic blocks this small: their images and the padded
  // sub-cells' starts outweigh the rows.)
  if (Dim == 3 && periodicAxes.empty() && particles->numOwned() > 0) TEST_COMPARE(4 * compactBytes, <, indexBytes);
  if (periodicAxes.empty()) return;

  FieldView x = particles->field(fields::position);
  for (int i = 0; i < particles->numOwned(); ++i)
    for (int a = 0; a < Dim; ++a)
      if (domain.settings().periodic[a]) x(i, a) += (a % 2 == 0 ? 2.5 : -1.7) * dx;
  domain.rebuild();
  mismatches = mismatchingRows(*particles, domain, pairs);
  TEST_EQUALITY_CONST(rowsDifferingFromIndexStorage(*particles, domain, compactBytes, indexBytes), 0);
  int outside = 0;
  const ConstFieldView moved = std::as_const(*particles).field(fields::position);
  for (int i = 0; i < particles->numOwned(); ++i)
    for (int a = 0; a < Dim; ++a)
      outside += moved(i, a) < domain.settings().lower[a] || moved(i, a) > domain.settings().upper[a];
  out << "after a drift across the faces: wrapped " << domain.counters().wrapped << ", removed "
      << domain.counters().removed << ", mismatching rows " << mismatches << "\n";
  TEST_EQUALITY_CONST(mismatches, 0);
  TEST_EQUALITY_CONST(outside, 0);
  TEST_EQUALITY(particles->numGlobal(), total);
  TEST_EQUALITY_CONST(domain.counters().removed, 0);
  TEST_COMPARE(domain.counters().wrapped, >, 0);
}

// release() frees every row; a build afterwards gives the rows it had.
template <int Dim>
void checkReleaseAndBuildAgain(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = Dim == 2 ? 0.025 : 0.08;
  auto particles = testing::makeBlock<Dim>(comm, dx, 0.3);
  ParticleDomain<Dim> domain(*particles, testing::unitDomain<Dim>(2.6 * dx, 0.3 * dx));
  domain.rebuild();
  const auto rowsById = [&](const NeighborList<Dim>& list) {
    std::vector<std::vector<GlobalId>> rows(list.numRows());
    for (int i = 0; i < list.numRows(); ++i)
      list.forEachNeighbor(i, [&](int j) { rows[i].push_back(particles->id(j)); });
    return rows;
  };
  NeighborList<Dim> list;
  list.build(*particles, domain.grid(), domain.neighbors().radius());
  const auto before = rowsById(list);
  const std::size_t held = list.bytes();
  list.release();
  out << "rows " << before.size() << ", bytes " << held << " held, " << list.bytes() << " released\n";
  TEST_EQUALITY_CONST(list.numRows(), 0);
  TEST_EQUALITY_CONST(list.numPairs(), 0u);
  TEST_EQUALITY(list.bytes(), NeighborList<Dim>().bytes());
  list.build(*particles, domain.grid(), domain.neighbors().radius());
  TEST_EQUALITY(list.numRows(), particles->numOwned());
  TEST_ASSERT(rowsById(list) == before);
  TEST_ASSERT(rowsById(domain.neighbors()) == before);
}

template <int Dim>
void checkGhostRefresh(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto particles = testing::makeBlock<Dim>(comm, Dim == 2 ? 0.02 : 0.08, 0.3);
  ParticleDomain<Dim> domain(*particles, testing::unitDomain<Dim>(0.17, 0.0));
  domain.rebuild();
  if (comm->getSize() > 1) TEST_COMPARE(particles->numGhosts(), >, 0);
  particles->addField("tag", 2);
  FieldView tag = particles->field("tag");
  for (int i = 0; i < particles->numOwned(); ++i) {
    tag(i, 0) = 3.0 * particles->id(i) + 1.0;
    tag(i, 1) = -static_cast<double>(particles->id(i));
  }
  for (int i = particles->numOwned(); i < particles->numLocal(); ++i) tag(i, 0) = tag(i, 1) = -7.0;
  domain.updateGhosts({"tag"});
  tag = particles->field("tag");
  int wrong = 0;
  for (int i = particles->numOwned(); i < particles->numLocal(); ++i)
    if (tag(i, 0) != 3.0 * particles->id(i) + 1.0 || tag(i, 1) != -static_cast<double>(particles->id(i))) ++wrong;
  TEST_EQUALITY_CONST(wrong, 0);
}
}  // namespace

TEUCHOS_UNIT_TEST(NeighborList, LatticeMatchesBruteForce2D)
{
  checkAgainstBruteForce<2>(0.0, "", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, RandomCloudMatchesBruteForce2D)
{
  checkAgainstBruteForce<2>(0.5, "", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, LatticeMatchesBruteForce3D)
{
  checkAgainstBruteForce<3>(0.0, "", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, RandomCloudMatchesBruteForce3D)
{
  checkAgainstBruteForce<3>(0.5, "", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, PeriodicLatticeMatchesBruteForce2D)
{
  checkAgainstBruteForce<2>(0.0, "XY", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, PeriodicCloudMatchesBruteForce2D)
{
  checkAgainstBruteForce<2>(0.5, "XY", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, PeriodicXCloudMatchesBruteForce2D)
{
  checkAgainstBruteForce<2>(0.5, "X", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, PeriodicYCloudMatchesBruteForce2D)
{
  checkAgainstBruteForce<2>(0.5, "Y", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, PeriodicLatticeMatchesBruteForce3D)
{
  checkAgainstBruteForce<3>(0.0, "XYZ", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, PeriodicCloudMatchesBruteForce3D)
{
  checkAgainstBruteForce<3>(0.5, "XYZ", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, PeriodicXZCloudMatchesBruteForce3D)
{
  checkAgainstBruteForce<3>(0.5, "XZ", out, success);
}
TEUCHOS_UNIT_TEST(NeighborList, WideSupportCloudMatchesBruteForce2D)
{
  checkAgainstBruteForce<2>(0.5, "", out, success, 8.0);
}
TEUCHOS_UNIT_TEST(NeighborList, WideSupportPeriodicCloudMatchesBruteForce2D)
{
  checkAgainstBruteForce<2>(0.5, "XY", out, success, 8.0);
}
TEUCHOS_UNIT_TEST(NeighborList, WideSupportCloudMatchesBruteForce3D)
{
  checkAgainstBruteForce<3>(0.5, "", out, success, 4.0);
}
TEUCHOS_UNIT_TEST(NeighborList, ReleaseThenBuildGivesTheSameRows2D)
{
  checkReleaseAndBuildAgain<2>(out, success);
}

TEUCHOS_UNIT_TEST(NeighborList, ReleaseThenBuildGivesTheSameRows3D)
{
  checkReleaseAndBuildAgain<3>(out, success);
}

TEUCHOS_UNIT_TEST(Ghosts, RefreshCopiesOwnedValues2D)
{
  checkGhostRefresh<2>(out, success);
}
TEUCHOS_UNIT_TEST(Ghosts, RefreshCopiesOwnedValues3D)
{
  checkGhostRefresh<3>(out, success);
}
