// Tsunami gauges (probes/TsunamiGauges.hpp) over a stepped bed of wall
// particles: floor z = 0 for x < 0.5, a step up to z = 0.2 beyond, three
// layers deep; still water up to L = 0.5, raised to 0.55 over x > 0.8. Each
// gauge finds its own bed from the particles and reads depth = level - bed
// and eta = level - L, within dx/2 (the water-level gauges' tolerance: the
// top row lies dx/2 below the nominal surface, and C = 1/2 falls between it
// and the surface); the bed itself exactly (the wall's top row at -dx/2 or
// 0.2 - dx/2, plus dx/2).
// Depth-averaged velocity: a uniform u0 reads u0 to round-off; a two-layer
// flow (u1 below z = 0.25, 0 above) reads u1 * 0.25 / depth within
// u1 * 2 dx / depth (the Shepard interpolant smears the jump over a kernel
// support, symmetric about it to first order, and the top and bottom
// samples see a truncated support; 2 dx bounds both).
// The readings are the same to the bit on every rank count.
#include <cmath>
#include <utility>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "core/Kernel.hpp"
#include "probes/TsunamiGauges.hpp"
#include "scene/ParticleBuilder.hpp"

namespace {
using namespace nami;

constexpr double dx = 0.01, level = 0.5;

// Velocity of a fluid particle: u(x, z) as given; walls 0.
template <class Velocity>
std::unique_ptr<ParticleSet<2>> steppedBed(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, Velocity velocity)
{
  const std::vector<LatticeBox<2>> boxes{LatticeBox<2>({0.0, 0.0}, {0.5, level}, dx, ParticleKind::Fluid),
                                         LatticeBox<2>({0.5, 0.2}, {0.8, level}, dx, ParticleKind::Fluid),
                                         LatticeBox<2>({0.8, 0.2}, {1.0, level + 0.05}, dx, ParticleKind::Fluid),
                                         LatticeBox<2>({-0.03, -0.03}, {0.5, 0.0}, dx, ParticleKind::Wall),
                                         LatticeBox<2>({0.5, -0.03}, {1.03, 0.2}, dx, ParticleKind::Wall)};
  auto particles = buildParticles<2>(comm, boxes, 1000.0);
  particles->addField(fields::density);
  particles->addField(fields::velocity, 2);
  const ConstFieldView x = std::as_const(*particles).field(fields::position);
  const ConstFieldView kind = std::as_const(*particles).field(fields::kind);
  const FieldView rho = particles->field(fields::density);
  const FieldView u = particles->field(fields::velocity);
  for (int i = 0; i < particles->numOwned(); ++i) {
    rho(i) = 1000.0;
    u(i, 0) = kind(i) == static_cast<double>(ParticleKind::Fluid) ? velocity(x(i, 0), x(i, 1)) : 0.0;
    u(i, 1) = 0.0;
  }
  return particles;
}

TsunamiGauges<2> gauges()
{
  std::vector<TsunamiGauge<2>> g;
  for (const auto& [name, x] : {std::pair<const char*, double>{"deep", 0.25}, {"shelf", 0.65}, {"crest", 0.9}})
    g.push_back(TsunamiGauge<2>{name, {x}, -1.0, 1.0});
  return TsunamiGauges<2>(g, level, dx);
}
}  // namespace

TEUCHOS_UNIT_TEST(TsunamiGauges, SteppedBed2D)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  const double u0 = 0.3;
  const auto readings = gauges().measure(*steppedBed(comm, [&](double, double) { return u0; }), kernel);
  const double beds[3] = {0.0, 0.2, 0.2}, etas[3] = {0.0, 0.0, 0.05};
  for (int g = 0; g < 3; ++g) {
    const auto& r = readings[g];
    out << "gauge " << g << ": bed " << r.bed << ", depth " << r.depth << ", eta " << r.eta << ", U " << r.velocity[0]
        << "\n";
    TEST_COMPARE(std::abs(r.bed - beds[g]), <=, 1e-12);
    TEST_COMPARE(std::abs(r.depth - (level + etas[g] - beds[g])), <=, 0.5 * dx);
    TEST_COMPARE(std::abs(r.eta - etas[g]), <=, 0.5 * dx);
    TEST_COMPARE(std::abs(r.velocity[0] - u0), <=, 1e-12);
  }
}

TEUCHOS_UNIT_TEST(TsunamiGauges, TwoLayerFlowIsDepthAveraged2D)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  const double u1 = 0.4, interface = 0.25;
  auto particles = steppedBed(comm, [&](double, double z) { return z < interface ? u1 : 0.0; });
  const auto readings = gauges().measure(*particles, kernel);
  // Deep gauge: bed 0, depth 0.5; shelf gauge: bed 0.2, so 0.05 of its 0.3 is in the lower layer.
  const double exact[2] = {u1 * interface / level, u1 * (interface - 0.2) / (level - 0.2)};
  for (int g = 0; g < 2; ++g) {
    const double depth = readings[g].depth;
    out << "gauge " << g << ": U " << readings[g].velocity[0] << ", exact " << exact[g] << "\n";
    TEST_COMPARE(std::abs(readings[g].velocity[0] - exact[g]), <=, u1 * 2.0 * dx / depth);
  }
  const auto alone = gauges().measure(
      *steppedBed(comm->split(comm->getRank(), 0), [&](double, double z) { return z < interface ? u1 : 0.0; }), kernel);
  for (int g = 0; g < 3; ++g) {
    TEST_EQUALITY(readings[g].eta, alone[g].eta);
    TEST_EQUALITY(readings[g].velocity[0], alone[g].velocity[0]);
  }
}

TEUCHOS_UNIT_TEST(TsunamiGauges, DryGaugeReadsNoSurface2D)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);
  const TsunamiGauges<2> dry({TsunamiGauge<2>{"land", {1.5}, 0.7, 1.0}}, level, dx);
  const auto r = dry.measure(*steppedBed(comm, [](double, double) { return 1.0; }), kernel);
  TEST_ASSERT(std::isnan(r[0].eta));
  TEST_EQUALITY_CONST(r[0].depth, 0.0);
  TEST_EQUALITY_CONST(r[0].bed, 0.7);  // no wall particle in the column: Bottom
}
