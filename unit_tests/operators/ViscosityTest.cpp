// The viscous term of the predictor, seed eq. (5), in Morris's form
// (operators/Viscosity.hpp), on lattice blocks built by the real scene code,
// at 1, 2 and 3 ranks, 2D and 3D. A quadratic velocity u_a = c_a + G_ab x_b
// + x.Q^a x / 2 has nu lap u_a = nu tr Q^a; on every fluid particle two
// supports inside the block (so that its neighbours' volumes are the
// lattice's) the velocity change is dt nu Lambda tr Q^a to rounding, with
// Lambda the lattice factor of the eta-regularised Laplacian
// (OperatorsTestSupport.hpp): the linear part drops out, as it must.
//  - laminar: nu alone;
//  - with a uniform eddy viscosity nu_t: (nu + nu_t), the pair's
//    2 nu + nu_t,i + nu_t,j; and the new nu_t the same pass forms is
//    (C_s dx)^2 |S| of the exact gradient at the particle (the lattice
//    gradient of a quadratic is exact there, the even part cancelling).
#include <cmath>
#include <limits>
#include <vector>

#include <Teuchos_UnitTestHarness.hpp>

#include "operators/EddyViscosity.hpp"
#include "operators/NeighborLoop.hpp"
#include "operators/OperatorsTestSupport.hpp"
#include "operators/Viscosity.hpp"

namespace {
using namespace nami;
using namespace nami::testing;

constexpr double rho0 = 1000.0, dt = 1e-3, nu = 1e-2, cs = 0.12, eps = std::numeric_limits<double>::epsilon();
constexpr double G[3][3] = {{0.3, -1.1, 0.4}, {0.9, 0.5, -0.2}, {-0.6, 0.7, -0.1}};
constexpr double Q[3][3][3] = {{{4.0, 1.5, -1.0}, {1.5, 2.0, 0.5}, {-1.0, 0.5, 3.0}},
                               {{-2.0, 0.5, 0.0}, {0.5, 5.0, 1.0}, {0.0, 1.0, 1.0}},
                               {{1.0, 0.0, 2.0}, {0.0, -3.0, 0.5}, {2.0, 0.5, 4.0}}};

template <int Dim>
double velocityAt(const ConstFieldView& x, int i, int a)
{
  double v = 0.1 * (a + 1);
  for (int b = 0; b < Dim; ++b) {
    v += G[a][b] * x(i, b);
    for (int c = 0; c < Dim; ++c) v += 0.5 * Q[a][b][c] * x(i, b) * x(i, c);
  }
  return v;
}

/// (C_s dx)^2 sqrt(2 S:S) of the exact gradient G + Q x at particle i.
template <int Dim>
double exactEddyViscosity(const ConstFieldView& x, int i, double dx)
{
  double grad[Dim][Dim];
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) {
      grad[a][b] = G[a][b];
      for (int c = 0; c < Dim; ++c) grad[a][b] += Q[a][b][c] * x(i, c);
    }
  double ss = 0.0;
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) ss += 0.25 * (grad[a][b] + grad[b][a]) * (grad[a][b] + grad[b][a]);
  return cs * dx * cs * dx * std::sqrt(2.0 * ss);
}

template <int Dim>
void checkQuadraticVelocity(double dx, double eddy, Teuchos::FancyOStream& out, bool& success)
{
  auto sim = makeLatticeBlock<Dim>(Teuchos::DefaultComm<int>::getComm(), dx, rho0);
  auto& particles = sim->particles();
  const auto& comm = *particles.comm();
  if (eddy > 0.0) particles.addField(fields::eddyViscosity);
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  {
    const FieldView u = particles.field(fields::velocity);
    for (int i = 0; i < particles.numLocal(); ++i)
      for (int a = 0; a < Dim; ++a) u(i, a) = velocityAt<Dim>(x, i, a);
    if (eddy > 0.0) {
      const FieldView nuT = particles.field(fields::eddyViscosity);
      for (int i = 0; i < particles.numLocal(); ++i) nuT(i) = eddy;
    }
  }
  const double h = sim->kernel().smoothingLength(), eta2 = 0.01 * h * h;
  const double lambda = latticeLaplacianFactor(sim->kernel(), dx, eta2);
  const NeighborLoop<Dim> loop(sim->domain().neighbors(), x, sim->kernel());
  // Rounding bound of each row: (terms + 2) eps times the sum of the terms'
  // magnitudes (those of u_i and u_j, whose own rounding enters the
  // differences), plus that of the velocity the change is added to (|u| < 2).
  std::vector<double> rounding(particles.numOwned(), 0.0);
  {
    const ConstFieldView u = std::as_const(particles).field(fields::velocity);
    const ConstFieldView mass = std::as_const(particles).field(fields::mass);
    const ConstFieldView rho = std::as_const(particles).field(fields::density);
    for (int i = 0; i < particles.numOwned(); ++i) {
      double magnitude = 0.0;
      int terms = 0;
      loop.forEachPair(i, [&](int j, const double*, double, double F) {
        for (int a = 0; a < Dim; ++a)
          magnitude += mass(j) / rho(j) * std::abs(F) * (std::abs(u(i, a)) + std::abs(u(j, a)));
        ++terms;
      });
      rounding[i] = (terms + 2) * eps * dt * 2.0 * (nu + eddy) * magnitude + 4 * eps;
    }
  }
  double largest = 0.0;
  if (eddy > 0.0)
    largest = addTurbulentViscousVelocityChange(
        particles, loop, nu, eta2, dt, SmagorinskyModel{cs, dx, 1.0 / latticeGradientMoment(sim->kernel(), dx)});
  else
    addViscousVelocityChange(particles, loop, nu, eta2, dt);

  const ConstFieldView u = std::as_const(particles).field(fields::velocity);
  double worst = 0.0, beyondRounding = 0.0, scale = 0.0, eddyError = 0.0;
  int interior = 0;
  for (int a = 0; a < Dim; ++a) {
    double trace = 0.0;
    for (int b = 0; b < Dim; ++b) trace += Q[a][b][b];
    scale = std::max(scale, std::abs(dt * (nu + eddy) * lambda * trace));
  }
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (depthInUnitBox(particles, i) <= 2.0 * sim->kernel().support()) continue;
    ++interior;
    for (int a = 0; a < Dim; ++a) {
      double trace = 0.0;
      for (int b = 0; b < Dim; ++b) trace += Q[a][b][b];
      const double error = std::abs(u(i, a) - (velocityAt<Dim>(x, i, a) + dt * (nu + eddy) * lambda * trace));
      worst = std::max(worst, error);
      beyondRounding = std::max(beyondRounding, error / rounding[i]);
    }
    if (eddy > 0.0) {
      const double exact = exactEddyViscosity<Dim>(x, i, dx);
      eddyError = std::max(eddyError, std::abs(particles.field(fields::eddyViscosity)(i) - exact) / exact);
    }
  }
  worst = globalMax(comm, worst) / scale;
  beyondRounding = globalMax(comm, beyondRounding);
  eddyError = globalMax(comm, eddyError);
  out << Dim << "D, nu " << nu << ", nu_t " << eddy << ", " << globalSum(comm, interior)
      << " particles two supports inside (Lambda " << lambda << "): |du - dt (nu + nu_t) Lambda lap u| / |du| " << worst
      << ", largest / rounding bound " << beyondRounding;
  if (eddy > 0.0) out << "; new nu_t against (C_s dx)^2 |S| of the exact gradient: " << eddyError;
  out << "\n";
  TEST_COMPARE(globalSum(comm, interior), >, 30);
  TEST_COMPARE(beyondRounding, <=, 1.0);
  if (eddy > 0.0) {
    TEST_COMPARE(eddyError, <=, 1e-10);  // |S| ~ 1/s from sums of terms ~ 1/s: rounding
    TEST_COMPARE(globalMax(comm, largest), >, 0.0);
  }
}

TEUCHOS_UNIT_TEST(Viscosity, QuadraticVelocityGivesItsLaplacian2D)
{
  checkQuadraticVelocity<2>(0.02, 0.0, out, success);
}
TEUCHOS_UNIT_TEST(Viscosity, QuadraticVelocityGivesItsLaplacian3D)
{
  checkQuadraticVelocity<3>(0.05, 0.0, out, success);
}
TEUCHOS_UNIT_TEST(Viscosity, EddyViscosityAddsToTheLaminar2D)
{
  checkQuadraticVelocity<2>(0.02, 3e-2, out, success);
}
TEUCHOS_UNIT_TEST(Viscosity, EddyViscosityAddsToTheLaminar3D)
{
  checkQuadraticVelocity<3>(0.05, 3e-2, out, success);
}

}  // namespace
