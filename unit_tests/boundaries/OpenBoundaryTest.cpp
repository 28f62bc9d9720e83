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
// The same channel in 3D, 0.1 m wide (5 lateral columns in every layer):
// the counts times 5.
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

constexpr double width = 0.1;  // 3D: the channel's width, 5 lateral columns

template <int Dim>
struct Channel {
  std::unique_ptr<ParticleSet<Dim>> particles;
  std::unique_ptr<ParticleDomain<Dim>> domain;
  std::vector<std::unique_ptr<OpenBoundary<Dim>>> boundaries;
  GlobalId nextId = 0;
};

template <int Dim>
OpenBoundarySettings<Dim> boundaryAt(double position, int side, int label, std::shared_ptr<const InflowSeries> series)
{
  OpenBoundarySettings<Dim> s;
  s.path = label == 1 ? "Inflow" : "Open Outlet";
  s.label = label;
  s.position = position;
  s.side = side;
  s.layers = 3;
  s.bed = 0.0;
  s.level = 0.2;
  s.lateralLower = 0.0;
  s.lateralUpper = width;
  s.spacing = dx;
  s.series = std::move(series);
  return s;
}

/// A point (x, [y,] z).
template <int Dim>
Point<Dim> at(double x, double y, double z)
{
  Point<Dim> p{};
  p[0] = x;
  if (Dim == 3) p[1] = y;
  p[Dim - 1] = z;
  return p;
}

template <int Dim>
Channel<Dim> makeChannel(const std::shared_ptr<const InflowSeries>& series)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Channel<Dim> c;
  c.particles = buildParticles<Dim>(
      comm,
      {LatticeBox<Dim>(at<Dim>(0.24, 0.0, 0.0), at<Dim>(0.96, width, 0.2), dx, ParticleKind::Fluid),
       LatticeBox<Dim>(at<Dim>(0.0, 0.0, -0.06), at<Dim>(1.2, width, 0.0), dx, ParticleKind::Dummy)},
      1000.0);
  DomainSettings<Dim> settings;
  settings.lower = at<Dim>(-0.1, -0.1, -0.1);
  settings.upper = at<Dim>(1.3, width + 0.1, 0.4);
  settings.support = 2.0 * dx;
  settings.skin = 0.5 * dx;
  c.domain = std::make_unique<ParticleDomain<Dim>>(*c.particles, settings);
  c.domain->rebuild();
  c.boundaries.push_back(std::make_unique<OpenBoundary<Dim>>(boundaryAt<Dim>(0.3, 1, 1, series)));
  c.boundaries.push_back(std::make_unique<OpenBoundary<Dim>>(boundaryAt<Dim>(0.9, -1, 2, series)));
  OpenBoundary<Dim>::addFields(*c.particles);
  c.nextId = c.particles->numGlobal();  // the builder numbers 0 .. N-1
  return c;
}

template <int Dim, class Each>
std::vector<OpenBoundaryChanges<Dim>> forEachBoundary(Channel<Dim>& c, Each&& each)
{
  std::vector<OpenBoundaryChanges<Dim>> changes;
  for (auto& b : c.boundaries) changes.push_back(each(*b));
  return changes;
}

template <int Dim>
GlobalId fluidCount(const ParticleSet<Dim>& particles)
{
  const ConstFieldView kind = particles.field(fields::kind);
  GlobalId mine = 0, all = 0;
  for (int i = 0; i < particles.numOwned(); ++i) mine += kind(i) == fluidKind;
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(all));
  return all;
}

/// The closest pair of particles above the bed (owned - owned or ghost), over all ranks.
template <int Dim>
double closestPair(const ParticleSet<Dim>& particles, const ParticleDomain<Dim>& domain)
{
  const ConstFieldView x = particles.field(fields::position);
  double closest = 1e300, all = 0.0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (x(i, Dim - 1) < 0.0) continue;
    domain.neighbors().forEachNeighbor(i, [&](int j) {
      if (x(j, Dim - 1) < 0.0) return;
      double r2 = 0.0;
      for (int a = 0; a < Dim; ++a) r2 += (x(i, a) - x(j, a)) * (x(i, a) - x(j, a));
      closest = std::min(closest, std::sqrt(r2));
    });
  }
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_MIN, closest, Teuchos::outArg(all));
  return all;
}

/// The steady current of the header comment; `columns` lateral columns (1 in 2D).
template <int Dim>
void steadyCurrent(Teuchos::FancyOStream& out, bool& success)
{
  const GlobalId columns = Dim == 2 ? 1 : static_cast<GlobalId>(std::lround(width / dx));
  const GlobalId layer = 10 * columns;  // one layer of the buffer lattice, one column of the fluid
  const double U = 0.1, dt = 0.01;
  auto series = std::make_shared<InflowSeries>(std::vector<double>{0.0, 10.0}, std::vector<double>{0.0, 0.0},
                                               std::vector<double>{U, U}, 0.2, 9.81);
  Channel<Dim> c = makeChannel<Dim>(series);
  auto& particles = *c.particles;
  const int rank = particles.comm()->getRank();
  const auto owns = [&](const Point<Dim>& p) { return c.domain->ownerOf(p) == rank; };
  const GlobalId sceneParticles = particles.numGlobal();
  applyOpenBoundaryChanges<Dim>(particles, *c.domain, c.boundaries,
                                forEachBoundary(c, [&](auto& b) { return b.start(particles, 0.0, c.nextId, owns); }),
                                0.0);
  for (const auto& b : c.boundaries) {
    out << b->settings().path << ": scene fluid replaced " << b->counters().sceneFluid << ", buffer "
        << b->bufferParticles(particles) << "\n";
    TEST_EQUALITY(b->counters().sceneFluid, 3 * layer);
    TEST_EQUALITY(b->bufferParticles(particles), 3 * layer);
  }
  const GlobalId fluid0 = fluidCount(particles);
  TEST_EQUALITY(fluid0, 30 * layer);
  const GlobalId total0 = particles.numGlobal();
  TEST_EQUALITY(total0, sceneParticles);  // 6 layers replaced by 6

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
    applyOpenBoundaryChanges<Dim>(particles, *c.domain, c.boundaries,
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
      created += b->counters().created - 3 * layer;  // beyond the set-up's lattice
      discarded += b->counters().discarded;
    }
    const GlobalId fluid = fluidCount(particles);
    worstFluid = std::max(worstFluid, fluid > fluid0 ? fluid - fluid0 : fluid0 - fluid);
    // Discarded particles behind a buffer wait for the next rebuild: count those dropped.
    const GlobalId dropped = c.domain->counters().discarded - 6 * layer;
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
  const double ten = static_cast<double>(10 * layer), one = static_cast<double>(layer);
  TEST_ASSERT(budgetHeld);
  TEST_COMPARE(std::abs(static_cast<double>(in.handedToFluid) - ten), <=, one);
  TEST_COMPARE(std::abs(static_cast<double>(outlet.takenFromFluid) - ten), <=, one);
  TEST_EQUALITY(in.handedToFluid + 3 * layer,
                in.created);  // every particle created went into the fluid or is in the buffer
  TEST_EQUALITY(in.takenFromFluid, static_cast<GlobalId>(0));
  TEST_EQUALITY(outlet.handedToFluid, static_cast<GlobalId>(0));
  TEST_COMPARE(worstFluid, <=, layer);
  TEST_COMPARE(closest, >=, 0.999 * dx);
  TEST_EQUALITY(c.boundaries[0]->bufferParticles(particles), 3 * layer);
  TEST_COMPARE(std::abs(static_cast<double>(c.boundaries[1]->bufferParticles(particles)) - 3.0 * one), <=, one);
  TEST_EQUALITY(particles.numGlobal(),
                total0 + in.created - 3 * layer + outlet.created - 3 * layer - in.discarded - outlet.discarded);
  TEST_ASSERT(particles.ownedMap()->isOneToOne());
}

TEUCHOS_UNIT_TEST(OpenBoundary, SteadyCurrentKeepsTheMassBudget)
{
  steadyCurrent<2>(out, success);
}

TEUCHOS_UNIT_TEST(OpenBoundary, SteadyCurrentKeepsTheMassBudget3D)
{
  steadyCurrent<3>(out, success);
}

TEUCHOS_UNIT_TEST(OpenBoundary, RisingAndFallingSurfaceAddsAndDropsLevels)
{
  auto series = std::make_shared<InflowSeries>(std::vector<double>{0.0, 1.0, 2.0}, std::vector<double>{0.0, 0.04, 0.0},
                                               std::vector<double>{0.0, 0.0, 0.0}, 0.2, 9.81);
  Channel<2> c = makeChannel<2>(series);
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
