// The outflow plane (neighbors/OutflowPlane.hpp): fluid particles beyond it
// are deleted at the next rebuild, which a crossing asks for; wall particles
// beyond it stay; the deleted count and IDs are exact and the same at any
// rank count. The expected IDs are found here from the lattice alone (the
// box's position formula), not from the domain.
#include <algorithm>
#include <set>

#include <mpi.h>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "NeighborsTestSupport.hpp"
#include "core/RawMpi.hpp"

namespace {
using namespace nami;

std::set<GlobalId> gatherIds(const std::vector<GlobalId>& mine, const Teuchos::Comm<int>& comm)
{
  MPI_Comm raw = rawMpiComm(comm);
  int size = 0;
  MPI_Comm_size(raw, &size);
  const int n = static_cast<int>(mine.size());
  std::vector<int> counts(size), offsets(size + 1, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, raw);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  std::vector<GlobalId> all(offsets[size]);
  MPI_Allgatherv(mine.data(), n, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG_LONG, raw);
  return {all.begin(), all.end()};
}

void checkOutflow(int side, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = 0.05, plane = side > 0 ? 0.8 : 0.2, shift = side * 0.1;
  const LatticeBox<2> fluid({0.0, 0.0}, {1.0, 1.0}, dx, ParticleKind::Fluid);
  // A wall on each side, straddling the plane's far side.
  const LatticeBox<2> wall({-0.05, 0.0}, {1.05, 0.05}, dx, ParticleKind::Wall);
  auto particles = buildParticles<2>(comm, {fluid, wall}, 1000.0);
  DomainSettings<2> settings = testing::unitDomain<2>(2.0 * dx, 0.5 * dx);
  settings.outflow = OutflowPlane{0, plane, side};
  ParticleDomain<2> domain(*particles, settings);

  // Expected: beyond at the start; beyond after every fluid particle moved by `shift`.
  std::set<GlobalId> first, second;
  for (GlobalId k = 0; k < fluid.count(); ++k) {
    const double x = fluid.position(k)[0];
    if (side * (x - plane) > 0.0)
      first.insert(k);
    else if (side * (x + shift - plane) > 0.0)
      second.insert(k);
  }
  const GlobalId total = fluid.count() + wall.count();

  domain.rebuild();
  TEST_EQUALITY(domain.counters().deleted, static_cast<GlobalId>(first.size()));
  TEST_ASSERT(gatherIds(domain.lastDeleted(), *comm) == first);
  TEST_EQUALITY(particles->numGlobal(), total - static_cast<GlobalId>(first.size()));
  TEST_ASSERT(!domain.needsRebuild());  // nothing moved, nothing beyond

  FieldView x = particles->field(fields::position);
  const ConstFieldView kind = std::as_const(*particles).field(fields::kind);
  for (int i = 0; i < particles->numOwned(); ++i)
    if (kind(i) == static_cast<double>(ParticleKind::Fluid)) x(i, 0) += shift;
  TEST_ASSERT(domain.needsRebuild());
  domain.rebuild();
  TEST_EQUALITY(domain.counters().deleted, static_cast<GlobalId>(first.size() + second.size()));
  TEST_ASSERT(gatherIds(domain.lastDeleted(), *comm) == second);
  TEST_EQUALITY(particles->numGlobal(), total - static_cast<GlobalId>(first.size() + second.size()));
  TEST_EQUALITY_CONST(domain.counters().removed, 0);
  out << "side " << side << ": deleted " << first.size() << " then " << second.size() << " fluid particles, "
      << particles->numGlobal() << " of " << total << " left (the " << wall.count() << " wall particles stay)\n";
}
}  // namespace

TEUCHOS_UNIT_TEST(OutflowPlane, DeletesFluidBeyondThePlane)
{
  checkOutflow(1, out, success);
}

TEUCHOS_UNIT_TEST(OutflowPlane, DeletesFluidBelowThePlane)
{
  checkOutflow(-1, out, success);
}

TEUCHOS_UNIT_TEST(OutflowPlane, ACrossingAloneAsksForARebuild)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = 0.05;
  auto particles = buildParticles<2>(comm, {LatticeBox<2>({0.0, 0.0}, {1.0, 1.0}, dx, ParticleKind::Fluid)}, 1000.0);
  DomainSettings<2> settings = testing::unitDomain<2>(2.0 * dx, 2.0 * dx);
  settings.outflow = OutflowPlane{1, 0.96, 1};  // just above the top row (0.975): that row is deleted at once
  ParticleDomain<2> domain(*particles, settings);
  domain.rebuild();
  TEST_EQUALITY_CONST(domain.counters().deleted, 20);
  // One particle of the next row (0.925) moves up by 0.75 dx, across the
  // plane but less than skin/2 (1 dx): only the plane can ask for the rebuild.
  FieldView x = particles->field(fields::position);
  for (int i = 0; i < particles->numOwned(); ++i)
    if (particles->id(i) == 18 * 20 + 7) x(i, 1) += 0.75 * dx;
  TEST_ASSERT(domain.needsRebuild());
  domain.rebuild();
  TEST_EQUALITY_CONST(domain.counters().deleted, 21);
}
