// The rebuild rule (ParticleDomain::needsRebuild): a pair's distance changes
// by at most the sum of its two particles' displacements since the last
// rebuild, so the list, searched to support + skin, holds every pair inside
// the support until the two largest displacements of all particles add up
// to more than the skin. On a lattice block at 1, 2, 3 and 8 ranks, particles
// chosen by ID (so on whichever rank owns them) are moved by known fractions
// of the skin: one particle alone may move 0.6 skin (more than the skin/2 a
// per-particle rule would allow) without a rebuild, a second at 0.3 keeps the
// sum at 0.9, a third at 0.45 makes the largest two 1.05 and asks for one;
// a NaN position always does. Every rank gets the same answer.
#include <cmath>
#include <limits>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "NeighborsTestSupport.hpp"

namespace {
using namespace nami;

constexpr double dx = 0.05, support = 2.0 * dx, skin = 0.5 * dx;

template <int Dim>
void moveById(ParticleSet<Dim>& particles, GlobalId id, double distance)
{
  const FieldView x = particles.field(fields::position);
  for (int i = 0; i < particles.numOwned(); ++i)
    if (particles.id(i) == id) x(i, Dim - 1) += distance;
}

template <int Dim>
int agreed(const Teuchos::Comm<int>& comm, bool answer)
{
  const int mine = answer ? 1 : 0;
  int lowest = 0, highest = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, mine, Teuchos::outArg(lowest));
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, mine, Teuchos::outArg(highest));
  return lowest == highest ? highest : -1;  // -1: the ranks disagree
}

template <int Dim>
void checkRule(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Point<Dim> lower{}, upper;
  upper.fill(1.0);
  const LatticeBox<Dim> fluid(lower, upper, dx, ParticleKind::Fluid);
  auto particles = buildParticles<Dim>(comm, {fluid}, 1000.0);
  ParticleDomain<Dim> domain(*particles, testing::unitDomain<Dim>(support, skin));
  domain.rebuild();
  const GlobalId n = fluid.count();
  TEST_EQUALITY(agreed<Dim>(*comm, domain.needsRebuild()), 0);  // nothing moved

  moveById(*particles, 0, 0.6 * skin);
  TEST_EQUALITY(agreed<Dim>(*comm, domain.needsRebuild()), 0);  // 0.6 + 0: no pair closed by a skin
  moveById(*particles, n / 2, -0.3 * skin);
  TEST_EQUALITY(agreed<Dim>(*comm, domain.needsRebuild()), 0);  // 0.6 + 0.3
  moveById(*particles, n - 1, 0.45 * skin);
  TEST_EQUALITY(agreed<Dim>(*comm, domain.needsRebuild()), 1);  // 0.6 + 0.45 > 1

  domain.rebuild();
  TEST_EQUALITY(agreed<Dim>(*comm, domain.needsRebuild()), 0);  // measured from the new rebuild
  moveById(*particles, n / 3, 1.01 * skin);
  TEST_EQUALITY(agreed<Dim>(*comm, domain.needsRebuild()), 1);  // one particle past a whole skin

  domain.rebuild();
  moveById(*particles, n / 4, std::numeric_limits<double>::quiet_NaN());
  TEST_EQUALITY(agreed<Dim>(*comm, domain.needsRebuild()), 1);
  out << Dim << "D, " << n << " particles on " << comm->getSize() << " rank(s)\n";
}

TEUCHOS_UNIT_TEST(RebuildRule, LargestTwoDisplacements2D)
{
  checkRule<2>(out, success);
}
TEUCHOS_UNIT_TEST(RebuildRule, LargestTwoDisplacements3D)
{
  checkRule<3>(out, success);
}

}  // namespace
