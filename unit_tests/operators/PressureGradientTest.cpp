// The corrector of seed eqs. (6)-(7) (operators/PressureGradient.hpp) on
// lattice blocks built by the real scene code, at 1, 2 and 3 ranks, 2D and
// 3D: a linear pressure P = p0 + g.x leaves every fluid particle two
// supports inside the block with the velocity change -dt g / rho0, the
// constant acceleration -grad P / rho, to rounding.
//
// Why exactly: there rho_i = rho_j = rho0 and m_j = rho0 dx^Dim / S_W, so
//   sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) r_ij F_ij
//     = (1/rho0) sum_j (dx^Dim/S_W) (2 P_i - g.r_ij) r_ij F_ij = M g / rho0,
// the odd lattice sums vanishing and M the lattice gradient moment; the
// corrector's scale 1/M takes M out.
//
// The P_i term cancels on the lattice whatever its sign, so a second test
// checks the symmetric form itself: on a perturbed periodic lattice with a
// pressure that depends on the particle ID, the pair forces
// m_i m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij are antisymmetric in i, j,
// and the total momentum change sum_i m_i du_i is zero to rounding.
#include <cmath>
#include <limits>
#include <vector>

#include <Teuchos_UnitTestHarness.hpp>

#include "common/IdHash.hpp"
#include "operators/NeighborLoop.hpp"
#include "operators/OperatorsTestSupport.hpp"
#include "operators/PressureGradient.hpp"

namespace {
using namespace nami;
using namespace nami::testing;

constexpr double rho0 = 1000.0, dt = 1e-3, eps = std::numeric_limits<double>::epsilon();

template <int Dim>
void checkLinearPressureGivesConstantAcceleration(double dx, Teuchos::FancyOStream& out, bool& success)
{
  auto sim = makeLatticeBlock<Dim>(Teuchos::DefaultComm<int>::getComm(), dx, rho0);
  auto& particles = sim->particles();
  const auto& comm = *particles.comm();
  const double g[3] = {-3e3, 5e3, 2e3}, p0 = 1e5, u0[3] = {0.3, -0.2, 0.1};
  {
    const ConstFieldView x = std::as_const(particles).field(fields::position);
    const FieldView p = particles.field(fields::pressure);
    const FieldView u = particles.field(fields::velocity);
    for (int i = 0; i < particles.numLocal(); ++i) {
      p(i) = p0;
      for (int a = 0; a < Dim; ++a) {
        p(i) += g[a] * x(i, a);
        u(i, a) = u0[a];
      }
    }
  }
  const double moment = latticeGradientMoment(sim->kernel(), dx);
  const NeighborLoop<Dim> loop(sim->domain().neighbors(), std::as_const(particles).field(fields::position),
                               sim->kernel());
  // The rounding bound of each row: (terms + 2) eps times the sum of the
  // terms' magnitudes, m_j (|P_i| + |P_j|)/rho0^2 |r_ij F_ij| scaled, and the
  // rounding of the velocity the change is added to (|u| < 1 m/s).
  std::vector<double> rounding(particles.numOwned(), 0.0);
  {
    const ConstFieldView mass = std::as_const(particles).field(fields::mass);
    const ConstFieldView p = std::as_const(particles).field(fields::pressure);
    for (int i = 0; i < particles.numOwned(); ++i) {
      double magnitude = 0.0;
      int terms = 0;
      loop.forEachPair(i, [&](int j, const double*, double r, double F) {
        magnitude += mass(j) * (std::abs(p(i)) + std::abs(p(j))) / (rho0 * rho0) * r * std::abs(F);
        ++terms;
      });
      rounding[i] = (terms + 2) * eps * dt / moment * magnitude + 2 * eps;
    }
  }
  applyPressureCorrection(particles, loop, dt, 1.0 / moment);
  const ConstFieldView u = std::as_const(particles).field(fields::velocity);
  double worst = 0.0, beyondRounding = 0.0, change = 0.0;
  int interior = 0;
  for (int a = 0; a < Dim; ++a) change += (dt * g[a] / rho0) * (dt * g[a] / rho0);
  change = std::sqrt(change);
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (depthInUnitBox(particles, i) <= 2.0 * sim->kernel().support()) continue;
    ++interior;
    double error2 = 0.0;
    for (int a = 0; a < Dim; ++a) {
      const double e = u(i, a) - (u0[a] - dt * g[a] / rho0);
      error2 += e * e;
    }
    worst = std::max(worst, std::sqrt(error2));
    beyondRounding = std::max(beyondRounding, std::sqrt(error2) / rounding[i]);
  }
  worst = globalMax(comm, worst) / change;
  beyondRounding = globalMax(comm, beyondRounding);
  out << Dim << "D, " << globalSum(comm, interior) << " particles two supports inside (M " << moment
      << "): |du + dt grad P / rho0| / |dt grad P / rho0| " << worst << ", largest / rounding bound " << beyondRounding
      << "\n";
  TEST_COMPARE(globalSum(comm, interior), >, 30);
  TEST_COMPARE(beyondRounding, <=, 1.0);
}

TEUCHOS_UNIT_TEST(PressureGradient, LinearPressureGivesConstantAcceleration2D)
{
  checkLinearPressureGivesConstantAcceleration<2>(0.02, out, success);
}
TEUCHOS_UNIT_TEST(PressureGradient, LinearPressureGivesConstantAcceleration3D)
{
  checkLinearPressureGivesConstantAcceleration<3>(0.05, out, success);
}

TEUCHOS_UNIT_TEST(PressureGradient, ConservesMomentum)
{
  const double dx = 0.02;
  auto sim = makeLatticeBlock<2>(Teuchos::DefaultComm<int>::getComm(), dx, rho0, true, 0.2);
  auto& particles = sim->particles();
  const auto& comm = *particles.comm();
  {
    const FieldView p = particles.field(fields::pressure);
    for (int i = 0; i < particles.numOwned(); ++i) p(i) = 1e3 * (1.0 + 2.0 * hashToUnit(particles.id(i)));
  }
  sim->domain().updateGhosts({fields::pressure});
  const NeighborLoop<2> loop(sim->domain().neighbors(), std::as_const(particles).field(fields::position),
                             sim->kernel());
  applyPressureCorrection(particles, loop, dt, 1.0 / latticeGradientMoment(sim->kernel(), dx));
  const ConstFieldView u = std::as_const(particles).field(fields::velocity);
  const ConstFieldView mass = std::as_const(particles).field(fields::mass);
  double sums[3] = {0.0, 0.0, 0.0}, all[3];  // sum m du_x, sum m du_y, sum m |du|
  for (int i = 0; i < particles.numOwned(); ++i) {
    sums[0] += mass(i) * u(i, 0);
    sums[1] += mass(i) * u(i, 1);
    sums[2] += mass(i) * std::hypot(u(i, 0), u(i, 1));
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 3, sums, all);
  const double imbalance = std::hypot(all[0], all[1]) / all[2];
  out << "perturbed periodic lattice, " << particles.numGlobal() << " particles: |sum m du| / sum m |du| " << imbalance
      << "\n";
  // Each pair's two contributions cancel to the rounding of their ~30-term
  // rows; summed over 2500 rows of random sign, far below 1e-10.
  TEST_COMPARE(imbalance, <=, 1e-10);
}

}  // namespace
