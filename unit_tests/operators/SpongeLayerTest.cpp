// The sponge zone (operators/SpongeLayer.hpp): a uniform flow held in the
// zone decays after n steps as u0 / (1 + dt alpha_max s^2)^n, with s the
// position's fraction of the way from Start to End (clamped to [0, 1]),
// written here apart from SpongeZone::damping; before the zone and on walls
// nothing changes. The reference is evaluated by the same formula, so the
// tolerance is round-off over n multiplications (1e-13 relative).
#include <algorithm>
#include <cmath>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "operators/SpongeLayer.hpp"
#include "scene/ParticleBuilder.hpp"

namespace {
using namespace nami;

template <int Dim>
void checkDecay(double start, double end, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = 0.02, dt = 0.01, strength = 25.0, u0 = 0.3, v0 = -0.1;
  const int steps = 10;
  Point<Dim> lo{}, hi{}, wallLo{}, wallHi{};
  hi.fill(0.2);
  hi[0] = 1.0;
  wallHi = hi;
  wallLo[Dim - 1] = -0.06;
  wallHi[Dim - 1] = 0.0;
  auto particles = buildParticles<Dim>(
      comm, {LatticeBox<Dim>(lo, hi, dx, ParticleKind::Fluid), LatticeBox<Dim>(wallLo, wallHi, dx, ParticleKind::Wall)},
      1000.0);
  particles->addField(fields::velocity, Dim);
  FieldView u = particles->field(fields::velocity);
  for (int i = 0; i < particles->numOwned(); ++i) {
    u(i, 0) = u0;
    u(i, 1) = v0;
  }
  const SpongeZone zone{0, start, end, strength};
  for (int n = 0; n < steps; ++n) applySponge<Dim>(*particles, zone, dt);

  const ConstFieldView x = particles->field(fields::position);
  const ConstFieldView kind = particles->field(fields::kind);
  double worst = 0.0, deepest = 1.0;
  for (int i = 0; i < particles->numOwned(); ++i) {
    double factor = 1.0;
    if (kind(i) == static_cast<double>(ParticleKind::Fluid)) {
      double s = (x(i, 0) - start) / (end - start);
      s = s < 0.0 ? 0.0 : s > 1.0 ? 1.0 : s;
      factor = std::pow(1.0 + dt * strength * s * s, -steps);
    }
    deepest = std::min(deepest, u(i, 0) / u0);
    worst = std::max({worst, std::abs(u(i, 0) - factor * u0) / u0, std::abs(u(i, 1) - factor * v0) / std::abs(v0)});
  }
  out << Dim << "D zone " << start << " -> " << end << ": worst relative error " << worst
      << ", strongest reduction u/u0 = " << deepest << " (exp(-alpha_max t) = " << std::exp(-strength * dt * steps)
      << ")\n";
  TEST_COMPARE(worst, <=, 1e-13);
  // The zone's far part is reached: (1 + 0.25)^-10 = 0.107.
  TEST_COMPARE(std::abs(deepest - std::pow(1.25, -steps)), <=, 1e-13);
}
}  // namespace

TEUCHOS_UNIT_TEST(SpongeLayer, UniformFlowDecaysAsTheFormula2D)
{
  checkDecay<2>(0.5, 0.9, out, success);
}

TEUCHOS_UNIT_TEST(SpongeLayer, ZoneTowardsMinusX2D)
{
  checkDecay<2>(0.6, 0.1, out, success);
}

TEUCHOS_UNIT_TEST(SpongeLayer, UniformFlowDecaysAsTheFormula3D)
{
  checkDecay<3>(0.5, 0.9, out, success);
}
