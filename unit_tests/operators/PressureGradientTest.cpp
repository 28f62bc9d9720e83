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
// corrector's scale 1/M takes M out. A large p0 checks that the P_i term
// cancels rather than being left out of the pair sum.
#include <cmath>
#include <limits>
#include <vector>

#include <Teuchos_UnitTestHarness.hpp>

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

}  // namespace
