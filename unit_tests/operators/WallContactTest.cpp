// The wall contact (operators/WallContact.hpp) on a tank built by the real
// scene code (Scheme/Name = None), 2D and 3D, at 1, 2 and 3 ranks. A water
// column stands on the floor, away from the side walls, so the only fluid
// within the contact distance d = 1.1 dx of a boundary particle is its bottom
// layer, at dx above the floor's wall layer. There the floor is flat and
// symmetric about each particle, so the outward normal is the vertical:
//   - fluid moving down at w with a tangential part v keeps v and leaves with
//     vertical velocity -e w (e = 0: stopped; e = 1: reflected);
//   - on a floor moving down at w_b, the approach relative to it is removed,
//     so the particle leaves with the floor's vertical velocity;
//   - fluid moving up, and every layer above the bottom one, is untouched to
//     the bit;
// and the count returned is the bottom layer's size.
#include <cmath>
#include <memory>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "operators/NeighborLoop.hpp"
#include "operators/WallContact.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace {
using namespace nami;

constexpr double dx = 0.05;
constexpr double fluid = static_cast<double>(ParticleKind::Fluid);

template <int Dim>
std::unique_ptr<Simulation<Dim>> makeTank()
{
  Teuchos::ParameterList input("Nami");
  input.set("Dimension", Dim);
  input.sublist("Scheme").set("Name", std::string("None"));
  auto& scene = input.sublist("Scene");
  scene.set("Type", std::string("Tank"));
  scene.set("Particle Spacing", dx);
  scene.sublist("Tank").set("Inner Upper Corner", Teuchos::Array<double>(Dim, 1.0));
  Teuchos::Array<double> lo(Dim, 0.3), hi(Dim, 0.7);
  lo[Dim - 1] = 0.0;
  hi[Dim - 1] = 0.3;
  scene.sublist("Water Column").set("Lower Corner", lo);
  scene.sublist("Water Column").set("Upper Corner", hi);
  input.sublist("Domain").set("Lower Corner", Teuchos::Array<double>(Dim, -0.3));
  input.sublist("Domain").set("Upper Corner", Teuchos::Array<double>(Dim, 1.3));
  validateRunInput(input);
  auto sim = std::make_unique<Simulation<Dim>>(Teuchos::DefaultComm<int>::getComm(), input);
  sim->particles().addField(fields::velocity, Dim);
  return sim;
}

/// Sets fluid velocity (tangential v on axis 0, vertical w) and the
/// boundary's vertical velocity wb, applies the contact, and checks the
/// outcome stated at the top of the file.
template <int Dim>
void checkContact(double v, double w, double wb, double e, Teuchos::FancyOStream& out, bool& success)
{
  auto sim = makeTank<Dim>();
  auto& particles = sim->particles();
  const auto& comm = *particles.comm();
  constexpr int up = Dim - 1;
  {
    const ConstFieldView kind = std::as_const(particles).field(fields::kind);
    const FieldView u = particles.field(fields::velocity);
    for (int i = 0; i < particles.numLocal(); ++i) {
      for (int a = 0; a < Dim; ++a) u(i, a) = 0.0;
      if (kind(i) == fluid) {
        u(i, 0) = v;
        u(i, up) = w;
      } else {
        u(i, up) = wb;
      }
    }
  }
  const NeighborLoop<Dim> loop(sim->domain().neighbors(), std::as_const(particles).field(fields::position),
                               sim->kernel());
  const long changed = applyWallContact(particles, loop, WallContactSettings{1.1 * dx, e});
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const ConstFieldView u = std::as_const(particles).field(fields::velocity);
  const bool approaching = w < wb;
  const double expected = approaching ? wb - e * (w - wb) : w;
  long bottom = 0, wrong = 0;
  double worst = 0.0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != fluid) continue;
    if (x(i, up) < dx) {
      ++bottom;
      worst = std::max({worst, std::abs(u(i, 0) - v), std::abs(u(i, up) - expected)});
      for (int a = 1; a < up; ++a) worst = std::max(worst, std::abs(u(i, a)));
    } else {
      wrong += u(i, 0) != v || u(i, up) != w;
    }
  }
  long all[3] = {0, 0, 0}, mine[3] = {bottom, wrong, changed};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 3, mine, all);
  double worstAll = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, worst, Teuchos::outArg(worstAll));
  out << Dim << "D, v " << v << ", w " << w << ", floor " << wb << ", e " << e << ": bottom layer " << all[0]
      << ", changed " << all[2] << ", worst error " << worstAll << ", upper layers changed " << all[1] << "\n";
  const long layer = Dim == 2 ? 8 : 64;  // the column is 0.4 / dx = 8 particles wide
  TEST_EQUALITY(all[0], layer);
  TEST_EQUALITY(all[2], approaching ? layer : 0);
  TEST_EQUALITY(all[1], 0);
  TEST_COMPARE(worstAll, <=, 1e-12);
}

TEUCHOS_UNIT_TEST(WallContact, StopsTheApproachAndKeepsTheSlide2D)
{
  checkContact<2>(0.5, -1.0, 0.0, 0.0, out, success);
}
TEUCHOS_UNIT_TEST(WallContact, StopsTheApproachAndKeepsTheSlide3D)
{
  checkContact<3>(0.5, -1.0, 0.0, 0.0, out, success);
}
TEUCHOS_UNIT_TEST(WallContact, ReflectsWithRestitutionOne3D)
{
  checkContact<3>(0.5, -1.0, 0.0, 1.0, out, success);
}
TEUCHOS_UNIT_TEST(WallContact, HalfRestitution2D)
{
  checkContact<2>(0.0, -2.0, 0.0, 0.5, out, success);
}
TEUCHOS_UNIT_TEST(WallContact, LeavesWithAMovingFloor2D)
{
  checkContact<2>(0.3, -1.0, -0.4, 0.0, out, success);
}
TEUCHOS_UNIT_TEST(WallContact, LeavesWithAMovingFloor3D)
{
  checkContact<3>(0.3, -1.0, -0.4, 0.0, out, success);
}
TEUCHOS_UNIT_TEST(WallContact, LeavesDepartingFluidAlone3D)
{
  checkContact<3>(0.5, 1.0, 0.0, 0.0, out, success);
}
TEUCHOS_UNIT_TEST(WallContact, OffWithZeroDistance2D)
{
  auto sim = makeTank<2>();
  auto& particles = sim->particles();
  const FieldView u = particles.field(fields::velocity);
  for (int i = 0; i < particles.numLocal(); ++i) u(i, 1) = -1.0;
  const NeighborLoop<2> loop(sim->domain().neighbors(), std::as_const(particles).field(fields::position),
                             sim->kernel());
  TEST_EQUALITY(applyWallContact(particles, loop, WallContactSettings{0.0, 0.0}), 0L);
  for (int i = 0; i < particles.numOwned(); ++i) TEST_EQUALITY(u(i, 1), -1.0);
}

}  // namespace
