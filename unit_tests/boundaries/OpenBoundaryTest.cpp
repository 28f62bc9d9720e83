// Open boundaries (boundaries/OpenBoundary.hpp) on a channel of lattice
// particles, at 1, 2 and 3 ranks, with the fluid moved kinematically (no
// scheme): every fluid particle at the current U, so that the expected
// counts follow from the lattice alone.
//
// A channel 0.2 m deep at dx = 0.02 (10 levels) between an inflow plane at
// x = 0.3 and an outlet plane at x = 0.9, 3 buffer layers each, U = 0.1 m/s:
//  - set-up: the scene's fluid in each buffer zone (3 columns, 30 particles)
//    is replaced by a buffer lattice of 3 x 10;
//  - every step, the mass budget: fluid count change = handed to the fluid
//    - taken from it; particle count change = created - discarded;
//  - in 2 s the water moves 0.2 m = 10 columns: 100 particles (+-10, the
//    column on the plane) enter and leave; the buffers keep 30 each and the
//    fluid its 300 (+-10); no two particles come closer than dx;
//  - IDs stay one-to-one over the ranks.
// A surface rising 0.04 m and falling back (U = 0): the buffer gains two
// levels (z_j < z_0 + eta), then loses the one more than dx/2 above the
// surface (3 x 12, then 3 x 11).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>
#include <Tpetra_Map.hpp>

#include "boundaries/OpenBoundary.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "scene/ParticleBuilder.hpp"

namespace {
using namespace nami;
constexpr double dx = 0.02;
constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);

struct Channel {
  std::unique_ptr<ParticleSet<2>> particles;
  std::unique_ptr<ParticleDomain<2>> domain;
  std::vector<std::unique_ptr<OpenBoundary<2>>> boundaries;
  GlobalId nextId = 0;
};

OpenBoundarySettings<2> boundaryAt(double position, int side, int label, std::shared_ptr<const InflowSeries> series)
{
  OpenBoundarySettings<2> s;
  s.path = label == 1 ? "Inflow" : "Open Outlet";
  s.label = label;
  s.position = position;
  s.side = side;
  s.layers = 3;
  s.bed = 0.0;
  s.level = 0.2;
  s.spacing = dx;
  s.series = std::move(series);
  return s;
}

Channel makeChannel(const std::shared_ptr<const InflowSeries>& series)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Channel c;
  c.particles = buildParticles<2>(comm,
                                  {LatticeBox<2>({0.24, 0.0}, {0.96, 0.2}, dx, ParticleKind::Fluid),
                                   LatticeBox<2>({0.0, -0.06}, {1.2, 0.0}, dx, ParticleKind::Dummy)},
                                  1000.0);
  DomainSettings<2> settings;
  settings.lower = {-0.1, -0.1};
  settings.upper = {1.3, 0.4};
  settings.support = 2.0 * dx;
  settings.skin = 0.5 * dx;
  c.domain = std::make_unique<ParticleDomain<2>>(*c.particles, settings);
  c.domain->rebuild();
  c.boundaries.push_back(std::make_unique<OpenBoundary<2>>(boundaryAt(0.3, 1, 1, series)));
  c.boundaries.push_back(std::make_unique<OpenBoundary<2>>(boundaryAt(0.9, -1, 2, series)));
  OpenBoundary<2>::addFields(*c.particles);
  c.nextId = c.particles->numGlobal();  // the builder numbers 0 .. N-1
  return c;
}

template <class Each>
std::vector<OpenBoundaryChanges<2>> forEachBoundary(Channel& c, Each&& each)
{
  std::vector<OpenBoundaryChanges<2>> changes;
  for (auto& b : c.boundaries) changes.push_back(each(*b));
  return changes;
}

GlobalId fluidCount(const ParticleSet<2>& particles)
{
  const ConstFieldView kind = particles.field(fields::kind);
  GlobalId mine = 0, all = 0;
  for (int i = 0; i < particles.numOwned(); ++i) mine += kind(i) == fluidKind;
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(all));
  return all;
}

/// The closest pair of particles above the bed (owned - owned or ghost), over all ranks.
double closestPair(const ParticleSet<2>& particles, const ParticleDomain<2>& domain)
{
  const ConstFieldView x = particles.field(fields::position);
  double closest = 1e300, all = 0.0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (x(i, 1) < 0.0) continue;
    domain.neighbors().forEachNeighbor(i, [&](int j) {
      if (x(j, 1) < 0.0) return;
      closest = std::min(closest, std::hypot(x(i, 0) - x(j, 0), x(i, 1) - x(j, 1)));
    });
  }
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_MIN, closest, Teuchos::outArg(all));
  return all;
}

TEUCHOS_UNIT_TEST(OpenBoundary, SteadyCurrentKeepsTheMassBudget)
{
  const double U = 0.1, dt = 0.01;
  auto series = std::make_shared<InflowSeries>(std::vector<double>{0.0, 10.0}, std::vector<double>{0.0, 0.0},
                                               std::vector<double>{U, U}, 0.2, 9.81);
  Channel c = makeChannel(series);
  auto& particles = *c.particles;
  const int rank = particles.comm()->getRank();
  const auto owns = [&](const Point<2>& p) { return c.domain->ownerOf(p) == rank; };
  const GlobalId sceneParticles = particles.numGlobal();
  applyOpenBoundaryChanges<2>(particles, *c.domain, c.boundaries,
                              forEachBoundary(c, [&](auto& b) { return b.start(particles, 0.0, c.nextId, owns); }),
                              0.0);
  for (const auto& b : c.boundaries) {
    out << b->settings().path << ": scene fluid replaced " << b->counters().sceneFluid << ", buffer "
        << b->bufferParticles(particles) << "\n";
    TEST_EQUALITY(b->counters().sceneFluid, static_cast<GlobalId>(30));
    TEST_EQUALITY(b->bufferParticles(particles), static_cast<GlobalId>(30));
  }
  const GlobalId fluid0 = fluidCount(particles);
  TEST_EQUALITY(fluid0, static_cast<GlobalId>(300));
  const GlobalId total0 = particles.numGlobal();
  TEST_EQUALITY(total0, sceneParticles);  // 60 replaced by 60

  double t = 0.0, closest = 1e300;
  GlobalId worstFluid = 0;
  bool budgetHeld = true;
  for (int step = 0; step < 200; ++step) {
    const double t1 = t + dt;
    for (auto& b : c.boundaries) b->setStepKinematics(particles, t, t1);
    {
      const ConstFieldView kind = std::as_const(particles).field(fields::kind);
      const FieldView x = particles.field(fields::position);
      for (int i = 0; i < particles.numOwned(); ++i)
        if (kind(i) == fluidKind) x(i, 0) += U * dt;
    }
    applyOpenBoundaryChanges<2>(particles, *c.domain, c.boundaries,
                                forEachBoundary(c, [&](auto& b) { return b.update(particles, t1, c.nextId, owns); }),
                                t1);
    if (c.domain->needsRebuild())
      c.domain->rebuild();
    else
      c.domain->updateGhosts({fields::position});  // what a scheme's step does
    t = t1;
    GlobalId handed = 0, taken = 0, created = 0, discarded = 0;
    for (const auto& b : c.boundaries) {
      handed += b->counters().handedToFluid;
      taken += b->counters().takenFromFluid;
      created += b->counters().created - 30;  // beyond the set-up's lattice
      discarded += b->counters().discarded;
    }
    const GlobalId fluid = fluidCount(particles);
    worstFluid = std::max(worstFluid, fluid > fluid0 ? fluid - fluid0 : fluid0 - fluid);
    // Discarded particles behind a buffer wait for the next rebuild: count those dropped.
    const GlobalId dropped = c.domain->counters().discarded - 60;
    budgetHeld = budgetHeld && fluid - fluid0 == handed - taken &&
                 particles.numGlobal() - total0 == created - dropped && dropped <= discarded;
    closest = std::min(closest, closestPair(particles, *c.domain));
  }
  c.domain->rebuild();
  const auto& in = c.boundaries[0]->counters();
  const auto& outlet = c.boundaries[1]->counters();
  out << "after 2 s: inflow created " << in.created << ", handed " << in.handedToFluid << "; outlet taken "
      << outlet.takenFromFluid << ", discarded " << outlet.discarded << "; fluid " << fluidCount(particles)
      << " (worst change " << worstFluid << "), closest pair " << closest / dx << " dx\n";
  TEST_ASSERT(budgetHeld);
  TEST_COMPARE(std::abs(static_cast<double>(in.handedToFluid) - 100.0), <=, 10.0);
  TEST_COMPARE(std::abs(static_cast<double>(outlet.takenFromFluid) - 100.0), <=, 10.0);
  TEST_EQUALITY(in.handedToFluid + 30, in.created);  // every particle created went into the fluid or is in the buffer
  TEST_EQUALITY(in.takenFromFluid, static_cast<GlobalId>(0));
  TEST_EQUALITY(outlet.handedToFluid, static_cast<GlobalId>(0));
  TEST_COMPARE(worstFluid, <=, static_cast<GlobalId>(10));
  TEST_COMPARE(closest, >=, 0.999 * dx);
  TEST_EQUALITY(c.boundaries[0]->bufferParticles(particles), static_cast<GlobalId>(30));
  TEST_COMPARE(std::abs(static_cast<double>(c.boundaries[1]->bufferParticles(particles)) - 30.0), <=, 10.0);
  TEST_EQUALITY(particles.numGlobal(),
                total0 + in.created - 30 + outlet.created - 30 - in.discarded - outlet.discarded);
  TEST_ASSERT(particles.ownedMap()->isOneToOne());
}

TEUCHOS_UNIT_TEST(OpenBoundary, RisingAndFallingSurfaceAddsAndDropsLevels)
{
  auto series = std::make_shared<InflowSeries>(std::vector<double>{0.0, 1.0, 2.0}, std::vector<double>{0.0, 0.04, 0.0},
                                               std::vector<double>{0.0, 0.0, 0.0}, 0.2, 9.81);
  Channel c = makeChannel(series);
  auto& particles = *c.particles;
  const int rank = particles.comm()->getRank();
  const auto owns = [&](const Point<2>& p) { return c.domain->ownerOf(p) == rank; };
  applyOpenBoundaryChanges<2>(particles, *c.domain, c.boundaries,
                              forEachBoundary(c, [&](auto& b) { return b.start(particles, 0.0, c.nextId, owns); }),
                              0.0);
  GlobalId peak = 0;
  for (int step = 1; step <= 200; ++step) {
    const double t1 = 0.01 * step;
    applyOpenBoundaryChanges<2>(particles, *c.domain, c.boundaries,
                                forEachBoundary(c, [&](auto& b) { return b.update(particles, t1, c.nextId, owns); }),
                                t1);
    peak = std::max(peak, c.boundaries[0]->bufferParticles(particles));
  }
  const GlobalId last = c.boundaries[0]->bufferParticles(particles);
  out << "inflow buffer: peak " << peak << ", after the fall " << last << "\n";
  TEST_EQUALITY(peak, static_cast<GlobalId>(36));
  TEST_EQUALITY(last, static_cast<GlobalId>(33));
  TEST_EQUALITY(c.boundaries[1]->bufferParticles(particles), static_cast<GlobalId>(33));
  TEST_ASSERT(particles.ownedMap()->isOneToOne());
}

}  // namespace
