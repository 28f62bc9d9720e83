// The neighbour list against a brute-force O(N^2) search, compared by
// persistent IDs, for a lattice and a random cloud, in 2D and 3D, at the
// test's rank count; and ghost values after a refresh.
#include <algorithm>
#include <map>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>
#include <mpi.h>

#include "NeighborsTestSupport.hpp"
#include "core/RawMpi.hpp"

namespace {
using namespace nami;

// Every particle's ID and position, on every rank.
template <int Dim>
void gatherAll(const ParticleSet<Dim>& particles, std::vector<GlobalId>& ids, std::vector<double>& xs)
{
  MPI_Comm comm = rawMpiComm(*particles.comm());
  const int n = particles.numOwned();
  int size = 0;
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(size), offsets(size + 1, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  ids.resize(offsets[size]);
  MPI_Allgatherv(particles.ids(), n, MPI_LONG_LONG, ids.data(), counts.data(), offsets.data(), MPI_LONG_LONG, comm);
  const ConstFieldView x = particles.field(fields::position);
  std::vector<double> mine(static_cast<std::size_t>(n) * Dim);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < Dim; ++a) mine[i * Dim + a] = x(i, a);
  for (int r = 0; r <= size; ++r) offsets[r] *= Dim;
  for (int r = 0; r < size; ++r) counts[r] *= Dim;
  xs.resize(offsets[size]);
  MPI_Allgatherv(mine.data(), n * Dim, MPI_DOUBLE, xs.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
}

template <int Dim>
void checkAgainstBruteForce(double jitter, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = Dim == 2 ? 0.025 : 0.08;
  const double support = 2.6 * dx, skin = 0.3 * dx;
  auto particles = testing::makeBlock<Dim>(comm, dx, jitter);
  ParticleDomain<Dim> domain(*particles, testing::unitDomain<Dim>(support, skin));
  domain.rebuild();

  std::vector<GlobalId> allIds;
  std::vector<double> allX;
  gatherAll(*particles, allIds, allX);
  const double r2max = (support + skin) * (support + skin);
  const ConstFieldView x = std::as_const(*particles).field(fields::position);
  const auto& list = domain.neighbors();
  TEST_EQUALITY(list.numRows(), particles->numOwned());
  int mismatches = 0;
  std::size_t pairs = 0;
  for (int i = 0; i < particles->numOwned(); ++i) {
    std::vector<GlobalId> expected;
    for (std::size_t j = 0; j < allIds.size(); ++j) {
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double d = x(i, a) - allX[j * Dim + a];
        r2 += d * d;
      }
      if (r2 <= r2max && allIds[j] != particles->id(i)) expected.push_back(allIds[j]);
    }
    std::vector<GlobalId> found;
    list.forEachNeighbor(i, [&](int j) { found.push_back(particles->id(j)); });
    pairs += found.size();
    std::sort(expected.begin(), expected.end());
    std::sort(found.begin(), found.end());
    if (found != expected) ++mismatches;
  }
  out << "ranks " << comm->getSize() << ", owned " << particles->numOwned() << ", ghosts " << particles->numGhosts()
      << ", pairs " << pairs << ", mismatching rows " << mismatches << "\n";
  TEST_EQUALITY_CONST(mismatches, 0);
  TEST_COMPARE(pairs, >, 0u);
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

TEUCHOS_UNIT_TEST(NeighborList, LatticeMatchesBruteForce2D) { checkAgainstBruteForce<2>(0.0, out, success); }
TEUCHOS_UNIT_TEST(NeighborList, RandomCloudMatchesBruteForce2D) { checkAgainstBruteForce<2>(0.5, out, success); }
TEUCHOS_UNIT_TEST(NeighborList, LatticeMatchesBruteForce3D) { checkAgainstBruteForce<3>(0.0, out, success); }
TEUCHOS_UNIT_TEST(NeighborList, RandomCloudMatchesBruteForce3D) { checkAgainstBruteForce<3>(0.5, out, success); }
TEUCHOS_UNIT_TEST(Ghosts, RefreshCopiesOwnedValues2D) { checkGhostRefresh<2>(out, success); }
TEUCHOS_UNIT_TEST(Ghosts, RefreshCopiesOwnedValues3D) { checkGhostRefresh<3>(out, success); }
