// A rigid moving wall (boundaries/MovingWall.hpp) on particles built by the
// scene code, at 1, 2 and 3 ranks: a tank's left wall (3 x 50 lattice
// particles at dx = 0.02, counted from the lattice, not by the code under
// test) is selected by its box and nothing else (the floor beneath and the
// fluid beside it stay); moveTo(t) puts exactly those particles at
// x(0) + X(t) e; setKinematics(t) gives them X'(t) e and X''(t) e; the box
// they sweep over the motion's range is their own box shifted by it.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "boundaries/MovingWall.hpp"
#include "scene/ParticleBuilder.hpp"

namespace {
using namespace nami;

TEUCHOS_UNIT_TEST(MovingWall, MovesTheWallInItsBoxOnly)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = 0.02;
  auto particles = buildParticles<2>(comm,
                                     {LatticeBox<2>({0.0, 0.0}, {1.0, 0.5}, dx, ParticleKind::Fluid),
                                      LatticeBox<2>({-0.06, 0.0}, {0.0, 1.0}, dx, ParticleKind::Wall),
                                      LatticeBox<2>({-0.06, -0.06}, {1.06, 0.0}, dx, ParticleKind::Dummy)},
                                     1000.0);
  particles->addField(fields::velocity, 2);
  MovingWallSettings<2> s;
  s.lower = {-0.1, 0.0};
  s.upper = {0.0, 1.0};
  s.direction = {0.6, 0.8};
  // X(t) = t^3 on [0, 1], sampled finely: X'(0.5) = 0.75, X''(0.5) = 3.
  std::vector<double> t, x;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(0.001 * i);
    x.push_back(std::pow(0.001 * i, 3));
  }
  s.motion = std::make_shared<TabulatedMotion>(t, x);
  const MovingWall<2> wall(s);
  const GlobalId marked = wall.mark(*particles);
  out << "marked " << marked << " of " << particles->numGlobal() << " particles\n";
  TEST_EQUALITY(marked, static_cast<GlobalId>(3 * 50));

  const auto [lo, hi] = wall.sweptBox(*particles);
  out << "swept box (" << lo[0] << ", " << lo[1] << ") - (" << hi[0] << ", " << hi[1] << ")\n";
  TEST_FLOATING_EQUALITY(lo[0], -0.05, 1e-12);
  TEST_FLOATING_EQUALITY(hi[0], -0.01 + 0.6, 1e-12);
  TEST_FLOATING_EQUALITY(lo[1], 0.01, 1e-12);
  TEST_FLOATING_EQUALITY(hi[1], 0.99 + 0.8, 1e-12);

  const ConstFieldView kind = std::as_const(*particles).field(fields::kind);
  const ConstFieldView rest = std::as_const(*particles).field(fields::restPosition);
  const double time = 0.5, X = s.motion->displacement(time);
  wall.setKinematics(*particles, time);
  wall.moveTo(*particles, time);
  const ConstFieldView pos = std::as_const(*particles).field(fields::position);
  const ConstFieldView u = std::as_const(*particles).field(fields::velocity);
  const ConstFieldView a = std::as_const(*particles).field(fields::wallAcceleration);
  double worst = 0.0, still = 0.0, accelerationWorst = 0.0;
  int moved = 0;
  for (int i = 0; i < particles->numOwned(); ++i) {
    const bool inWall = kind(i) == static_cast<double>(ParticleKind::Wall);  // the left wall is the only Wall box
    if (inWall) {
      ++moved;
      for (int d = 0; d < 2; ++d) {
        worst = std::max(worst, std::abs(pos(i, d) - (rest(i, d) + X * s.direction[d])));
        worst = std::max(worst, std::abs(u(i, d) - 0.75 * s.direction[d]) / 0.75);
        accelerationWorst = std::max(accelerationWorst, std::abs(a(i, d) - 3.0 * s.direction[d]) / 3.0);
      }
    } else {
      for (int d = 0; d < 2; ++d)
        still = std::max({still, std::abs(pos(i, d) - rest(i, d)), std::abs(u(i, d)), std::abs(a(i, d))});
    }
  }
  int movedAll = 0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, moved, Teuchos::outArg(movedAll));
  double worstAll = 0.0, stillAll = 0.0, accelerationAll = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, worst, Teuchos::outArg(worstAll));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, accelerationWorst, Teuchos::outArg(accelerationAll));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, still, Teuchos::outArg(stillAll));
  out << "X(0.5) = " << X << "; largest error of position and velocity on the wall " << worstAll
      << ", of the acceleration (relative) " << accelerationAll << ", largest change elsewhere " << stillAll << "\n";
  TEST_EQUALITY(movedAll, 150);
  TEST_FLOATING_EQUALITY(X, 0.125, 1e-6);
  TEST_COMPARE(worstAll, <=, 1e-6);
  TEST_COMPARE(accelerationAll, <=, 1e-4);  // the spline's X'' of t^3 sampled every 1e-3, far from its ends
  TEST_EQUALITY_CONST(stillAll, 0.0);
}

}  // namespace
