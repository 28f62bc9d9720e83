// The pressure Poisson rows of seed eqs. (9)-(13) (operators/PressurePoisson.hpp)
// on lattice blocks and a tank built by the real scene code, at 1, 2 and 3 ranks:
//  - the operator sum_j A_ij (P_i - P_j) of eq. (10) with A_ij of eq. (12),
//    applied to a quadratic pressure, gives Lambda lap P on every row whose
//    support lies in the fluid, Lambda the lattice factor summed apart
//    (OperatorsTestSupport.hpp), to rounding: through the coefficients ISPH
//    puts in its matrix and through the pressure sums EISPH reads; and it is
//    the exact Laplacian within the bound the kernel's lattice consistency
//    puts on Lambda; 2D and 3D;
//  - the divergence term of B_i, eq. (13), on a linear velocity gives rho0/dt
//    M div u, M the lattice gradient moment, to rounding; 2D and 3D;
//  - the density-invariance term alpha (rho0 - rho_i)/dt^2 alone (u = 0) on
//    every fluid row, and without any Dirichlet row (a periodic box) B_i less
//    its mass-weighted mean;
//  - the boundary rows (Adami et al. 2012) give each wall and dummy particle
//    of a tank the hydrostatic pressure at its own height, exactly, from a
//    hydrostatic fluid; and, with the walls accelerating at a (a moving wall's
//    fields::wallAcceleration), the pressure of the accelerating frame,
//    grad P = rho0 (g - a), exactly.
#include <cmath>
#include <limits>
#include <vector>

#include <Teuchos_UnitTestHarness.hpp>

#include "common/IdHash.hpp"
#include "operators/NeighborLoop.hpp"
#include "operators/OperatorsTestSupport.hpp"
#include "operators/PressurePoisson.hpp"
#include "schemes/BoundaryPressure.hpp"

namespace {
using namespace nami;
using namespace nami::testing;

constexpr double rho0 = 1000.0, dt = 1e-3, eps = std::numeric_limits<double>::epsilon();

template <int Dim>
PressurePoissonSettings<Dim> settings(double alpha)
{
  PressurePoissonSettings<Dim> s;
  s.referenceDensity = rho0;
  s.densityRelaxation = alpha;
  s.etaSquaredFactor = 0.01;
  s.surfaceDensityRatio = 0.95;
  return s;
}

double spacingFor(int dim)
{
  return dim == 2 ? 0.02 : 0.05;
}

// P = p0 + g.x + x.Q x / 2, set on owned rows and ghosts; lap P = tr Q.
template <int Dim>
void checkQuadraticPressureGivesItsLaplacian(Teuchos::FancyOStream& out, bool& success)
{
  const double dx = spacingFor(Dim);
  auto sim = makeLatticeBlock<Dim>(Teuchos::DefaultComm<int>::getComm(), dx, rho0);
  auto& particles = sim->particles();
  const auto& comm = *particles.comm();
  const double Q[3][3] = {{4e4, 1.5e4, -1e4}, {1.5e4, 2e4, 5e3}, {-1e4, 5e3, 3e4}};
  const double g[3] = {-3e3, 5e3, 2e3}, p0 = 2e3;
  double laplacian = 0.0;
  for (int a = 0; a < Dim; ++a) laplacian += Q[a][a];
  {
    const ConstFieldView x = std::as_const(particles).field(fields::position);
    const FieldView p = particles.field(fields::pressure);
    for (int i = 0; i < particles.numLocal(); ++i) {
      double v = p0;
      for (int a = 0; a < Dim; ++a) {
        v += g[a] * x(i, a);
        for (int b = 0; b < Dim; ++b) v += 0.5 * Q[a][b] * x(i, a) * x(i, b);
      }
      p(i) = v;
    }
  }
  PressurePoisson<Dim> rows(settings<Dim>(0.0), sim->kernel());
  rows.prepare(particles, sim->domain().neighbors(), dt, true);

  const double h = sim->kernel().smoothingLength(), eta2 = 0.01 * h * h;
  const double lambda = latticeLaplacianFactor(sim->kernel(), dx, eta2);
  const double moment = latticeGradientMoment(sim->kernel(), dx);
  const double expected = lambda * laplacian;
  const ConstFieldView p = std::as_const(particles).field(fields::pressure);
  double viaCoefficients = 0.0, viaSums = 0.0, exact = 0.0, beyondRounding = 0.0;
  int interior = 0, misclassified = 0;
  for (int i = 0; i < rows.numRows(); ++i) {
    if (depthInUnitBox(particles, i) <= sim->kernel().support()) continue;  // the support must lie in the fluid
    ++interior;
    if (rows.row(i) != PressureRow::Fluid) {
      ++misclassified;
      continue;
    }
    double sum = 0.0, magnitude = 0.0;
    int terms = 0;
    rows.forEachFluidCoefficient(i, [&](int j, double a) {
      sum += a * (p(i) - p(j));
      magnitude += std::abs(a) * (std::abs(p(i)) + std::abs(p(j)));
      ++terms;
    });
    const double sums = p(i) * rows.coefficientSum(i) - rows.pressureSum(i);
    // Rounding of a sum of n terms: at most n eps times the sum of their magnitudes.
    const double rounding = (terms + 2) * eps * magnitude;
    viaCoefficients = std::max(viaCoefficients, std::abs(sum - expected));
    viaSums = std::max(viaSums, std::abs(sums - expected));
    exact = std::max(exact, std::abs(sum - laplacian));
    beyondRounding = std::max(beyondRounding, std::max(std::abs(sum - expected), std::abs(sums - expected)) / rounding);
  }
  const double bound = (1.0 - moment / (1.0 + eta2 / (dx * dx))) * std::abs(laplacian);
  viaCoefficients = globalMax(comm, viaCoefficients) / std::abs(expected);
  viaSums = globalMax(comm, viaSums) / std::abs(expected);
  exact = globalMax(comm, exact);
  beyondRounding = globalMax(comm, beyondRounding);
  out << Dim << "D, " << globalSum(comm, interior) << " rows with a full support: Lambda " << lambda << " (M " << moment
      << ", eta^2/dx^2 " << eta2 / (dx * dx) << "); relative error against Lambda lap P: coefficients "
      << viaCoefficients << ", pressure sums " << viaSums << " (largest / rounding bound " << beyondRounding
      << "); against lap P: " << exact / std::abs(laplacian) << " of lap P, bound " << bound / std::abs(laplacian)
      << "\n";
  TEST_COMPARE(globalSum(comm, interior), >, 100);
  TEST_EQUALITY_CONST(globalSum(comm, misclassified), 0);
  TEST_COMPARE(std::abs(latticeLaplacianFactor(sim->kernel(), dx, 0.0) - moment), <=, 1e-13);
  TEST_COMPARE(lambda, <=, moment);
  TEST_COMPARE(lambda, >=, moment / (1.0 + eta2 / (dx * dx)));
  TEST_COMPARE(beyondRounding, <=, 1.0);
  TEST_COMPARE(exact, <=, bound);
}

TEUCHOS_UNIT_TEST(PressurePoisson, QuadraticPressureGivesItsLaplacian2D)
{
  checkQuadraticPressureGivesItsLaplacian<2>(out, success);
}
TEUCHOS_UNIT_TEST(PressurePoisson, QuadraticPressureGivesItsLaplacian3D)
{
  checkQuadraticPressureGivesItsLaplacian<3>(out, success);
}

// u = c + G x on owned rows and ghosts, alpha = 0: B_i = rho0/dt M tr G on
// every row two supports inside the block (its neighbours' supports, and so
// their summation densities and volumes m_j/rho_j, are those of the lattice).
template <int Dim>
void checkDivergenceOfLinearVelocity(Teuchos::FancyOStream& out, bool& success)
{
  const double dx = spacingFor(Dim);
  auto sim = makeLatticeBlock<Dim>(Teuchos::DefaultComm<int>::getComm(), dx, rho0);
  auto& particles = sim->particles();
  const auto& comm = *particles.comm();
  const double G[3][3] = {{0.3, -1.1, 0.4}, {0.9, 0.5, -0.2}, {-0.6, 0.7, -0.1}};
  const double c[3] = {0.2, -0.4, 0.3};
  double divergence = 0.0;
  for (int a = 0; a < Dim; ++a) divergence += G[a][a];
  {
    const ConstFieldView x = std::as_const(particles).field(fields::position);
    const FieldView u = particles.field(fields::velocity);
    for (int i = 0; i < particles.numLocal(); ++i)
      for (int a = 0; a < Dim; ++a) {
        u(i, a) = c[a];
        for (int b = 0; b < Dim; ++b) u(i, a) += G[a][b] * x(i, b);
      }
  }
  PressurePoisson<Dim> rows(settings<Dim>(0.0), sim->kernel());
  rows.prepare(particles, sim->domain().neighbors(), dt);

  const double moment = latticeLaplacianFactor(sim->kernel(), dx, 0.0);
  const double expected = rho0 / dt * moment * divergence;
  const ConstFieldView u = std::as_const(particles).field(fields::velocity);
  const ConstFieldView mass = std::as_const(particles).field(fields::mass);
  const ConstFieldView rho = std::as_const(particles).field(fields::density);
  const NeighborLoop<Dim> loop(sim->domain().neighbors(), std::as_const(particles).field(fields::position),
                               sim->kernel());
  double worst = 0.0, beyondRounding = 0.0;
  int interior = 0;
  for (int i = 0; i < rows.numRows(); ++i) {
    if (depthInUnitBox(particles, i) <= 2.0 * sim->kernel().support()) continue;
    ++interior;
    double magnitude = 0.0;
    int terms = 0;
    loop.forEachPair(i, [&](int j, const double* rij, double, double F) {
      for (int a = 0; a < Dim; ++a)
        magnitude += mass(j) / rho(j) * (std::abs(u(j, a)) + std::abs(u(i, a))) * std::abs(rij[a] * F);
      ++terms;
    });
    const double error = rows.row(i) == PressureRow::Fluid ? std::abs(rows.source(i) - expected) : 1e300;
    worst = std::max(worst, error);
    beyondRounding = std::max(beyondRounding, error / ((Dim * terms + 4) * eps * rho0 / dt * magnitude));
  }
  worst = globalMax(comm, worst) / std::abs(expected);
  beyondRounding = globalMax(comm, beyondRounding);
  out << Dim << "D, " << globalSum(comm, interior) << " rows two supports inside: B_i against rho0/dt M div u (M "
      << moment << "): relative error " << worst << ", largest / rounding bound " << beyondRounding << "\n";
  TEST_COMPARE(globalSum(comm, interior), >, 30);
  TEST_COMPARE(beyondRounding, <=, 1.0);
}

TEUCHOS_UNIT_TEST(PressurePoisson, DivergenceOfLinearVelocity2D)
{
  checkDivergenceOfLinearVelocity<2>(out, success);
}
TEUCHOS_UNIT_TEST(PressurePoisson, DivergenceOfLinearVelocity3D)
{
  checkDivergenceOfLinearVelocity<3>(out, success);
}

/// Densities rho0 (1 + 0.02 (hash(id) - 1/2)) on owned rows where `where`
/// holds, ghosts refreshed.
template <int Dim, class Where>
void perturbDensity(Simulation<Dim>& sim, Where&& where)
{
  auto& particles = sim.particles();
  const FieldView rho = particles.field(fields::density);
  for (int i = 0; i < particles.numOwned(); ++i)
    if (where(i)) rho(i) = rho0 * (1.0 + 0.02 * (hashToUnit(particles.id(i)) - 0.5));
  sim.domain().updateGhosts({fields::density});
}

// u = 0: B_i = alpha (rho0 - rho_i) / dt^2 on every fluid row, the free
// surface rows (rho_i < beta rho0) keeping the problem a Dirichlet one.
TEUCHOS_UNIT_TEST(PressurePoisson, DensityInvarianceTerm)
{
  const double alpha = 0.01, dx = 0.02;
  auto sim = makeLatticeBlock<2>(Teuchos::DefaultComm<int>::getComm(), dx, rho0);
  const auto& comm = *sim->particles().comm();
  const double support = sim->kernel().support();
  perturbDensity(*sim, [&](int i) { return depthInUnitBox(sim->particles(), i) > support; });
  PressurePoisson<2> rows(settings<2>(alpha), sim->kernel());
  rows.prepare(sim->particles(), sim->domain().neighbors(), dt);
  const ConstFieldView rho = std::as_const(sim->particles()).field(fields::density);
  const double scale = alpha * 0.01 * rho0 / (dt * dt);
  double worst = 0.0;
  int fluid = 0, surface = 0;
  for (int i = 0; i < rows.numRows(); ++i) {
    if (rows.row(i) != PressureRow::Fluid) {
      surface += rows.row(i) == PressureRow::Surface;
      continue;
    }
    ++fluid;
    const double expected = alpha * (rho0 - rho(i)) / (dt * dt);
    worst = std::max(worst, std::abs(rows.source(i) - expected) / std::max(std::abs(expected), scale));
  }
  worst = globalMax(comm, worst);
  out << globalSum(comm, fluid) << " fluid rows, " << globalSum(comm, surface)
      << " surface rows: largest |B_i - alpha (rho0 - rho_i)/dt^2|, relative " << worst << "\n";
  TEST_ASSERT(rows.hasDirichletRows());
  TEST_COMPARE(globalSum(comm, surface), >, 100);
  TEST_COMPARE(globalSum(comm, fluid), >, 1000);
  TEST_COMPARE(worst, <=, 4 * eps);  // two roundings each way, the divergence exactly 0
}

// release() frees the rows until the next prepare(), which forms the same
// rows again: a rebuild relies on both.
TEUCHOS_UNIT_TEST(PressurePoisson, ReleasedRowsArePreparedAgainUnchanged)
{
  auto sim = makeLatticeBlock<2>(Teuchos::DefaultComm<int>::getComm(), 0.02, rho0);
  const double support = sim->kernel().support();
  perturbDensity(*sim, [&](int i) { return depthInUnitBox(sim->particles(), i) > support; });
  PressurePoisson<2> rows(settings<2>(0.01), sim->kernel());
  rows.prepare(sim->particles(), sim->domain().neighbors(), dt, true);
  std::vector<double> before;
  for (int i = 0; i < rows.numRows(); ++i)
    before.insert(before.end(), {static_cast<double>(rows.row(i)), rows.source(i), rows.coefficientSum(i)});
  const std::size_t held = rows.bytes();
  rows.release();
  out << "rows " << before.size() / 3 << ", bytes " << held << " held, " << rows.bytes() << " released\n";
  TEST_EQUALITY_CONST(rows.numRows(), 0);
  TEST_ASSERT(!rows.hasPressureSums());
  TEST_EQUALITY_CONST(rows.bytes(), 0u);
  rows.prepare(sim->particles(), sim->domain().neighbors(), dt, true);
  std::vector<double> after;
  for (int i = 0; i < rows.numRows(); ++i)
    after.insert(after.end(), {static_cast<double>(rows.row(i)), rows.source(i), rows.coefficientSum(i)});
  TEST_COMPARE(before.size(), >, 0u);
  TEST_ASSERT(after == before);
}

// A periodic box: no surface and no boundary row, so sum_i m_i B_i = 0 is
// the condition for a solution and prepare() removes the mass-weighted mean.
TEUCHOS_UNIT_TEST(PressurePoisson, ClosedBoxLosesTheMeanOfItsSource)
{
  const double alpha = 0.01, dx = 0.02;
  auto sim = makeLatticeBlock<2>(Teuchos::DefaultComm<int>::getComm(), dx, rho0, true);
  auto& particles = sim->particles();
  const auto& comm = *particles.comm();
  perturbDensity(*sim, [](int) { return true; });
  PressurePoisson<2> rows(settings<2>(alpha), sim->kernel());
  rows.prepare(particles, sim->domain().neighbors(), dt);
  const ConstFieldView rho = std::as_const(particles).field(fields::density);
  const ConstFieldView mass = std::as_const(particles).field(fields::mass);
  double sums[3] = {0.0, 0.0, 0.0}, all[3];  // sum m B_unsolvable, sum m, sum m B
  int fluid = 0;
  for (int i = 0; i < rows.numRows(); ++i) {
    fluid += rows.row(i) == PressureRow::Fluid;
    sums[0] += mass(i) * alpha * (rho0 - rho(i)) / (dt * dt);
    sums[1] += mass(i);
    sums[2] += mass(i) * rows.source(i);
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 3, sums, all);
  const double mean = all[0] / all[1], scale = alpha * 0.01 * rho0 / (dt * dt);
  double worst = 0.0;
  for (int i = 0; i < rows.numRows(); ++i)
    worst = std::max(worst, std::abs(rows.source(i) - (alpha * (rho0 - rho(i)) / (dt * dt) - mean)) / scale);
  worst = globalMax(comm, worst);
  out << "periodic box, " << globalSum(comm, fluid) << " fluid rows of " << particles.numGlobal()
      << ": mass-weighted mean of the source " << mean / scale << " (of alpha 0.01 rho0/dt^2), after prepare "
      << all[2] / all[1] / scale << "; largest |B_i - (B_i - mean)| " << worst << "\n";
  TEST_ASSERT(!rows.hasDirichletRows());
  TEST_EQUALITY(globalSum(comm, fluid), static_cast<int>(particles.numGlobal()));
  TEST_COMPARE(std::abs(mean), >, 1e-3 * scale);  // there was a mean to remove
  TEST_COMPARE(worst, <=, 1e-12);                 // the mean of 2500 terms: its rounding, the terms' own 1e-16
  TEST_COMPARE(std::abs(all[2] / all[1]), <=, 1e-12 * scale);
}

// A tank at rest, fluid and density rho0 everywhere, P_f = rho0 |g| (H - y_f):
// P_b = sum_f w_bf P_f + g.sum_f rho_f (x_b - x_f) W_bf / sum_f W_bf is then
// rho0 |g| (H - y_b) exactly, the hydrostatic pressure at the wall particle's
// own height, for every wall and dummy particle with fluid in its support.
// With every wall and dummy particle accelerating at a (the frame of a tank
// that moves so), the fluid's pressure P_f = rho0 (g - a).(x_f - x_s) and
// P_b from (g - a) in place of g is rho0 (g - a).(x_b - x_s) exactly; g alone
// would miss it by rho0 a.(x_b - x_f) averaged, about rho0 |a| h.
template <int Dim>
void checkBoundaryRowsExtrapolateHydrostatics(Teuchos::FancyOStream& out, bool& success,
                                              const Point<Dim>& acceleration = {})
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Teuchos::ParameterList input("Nami");
  input.set("Dimension", Dim);
  input.sublist("Scheme").set("Name", std::string("None"));
  input.sublist("Scene").set("Particle Spacing", Dim == 2 ? 0.025 : 0.05);
  validateRunInput(input);  // the default Tank: the unit box, the water column half full
  Simulation<Dim> sim(comm, input);
  auto& particles = sim.particles();
  particles.addField(fields::velocity, Dim);
  particles.addField(fields::pressure);
  particles.addField(fields::density);
  const double gravity = 9.81, height = 0.5;
  Point<Dim> effective{};  // g - a
  for (int a = 0; a < Dim; ++a) effective[a] = (a == Dim - 1 ? -gravity : 0.0) - acceleration[a];
  Point<Dim> surface{};  // x_s: a point where P = 0
  surface[Dim - 1] = height;
  auto exact = [&](const ConstFieldView& x, int i) {
    double v = 0.0;
    for (int a = 0; a < Dim; ++a) v += rho0 * effective[a] * (x(i, a) - surface[a]);
    return v;
  };
  bool moving = false;
  for (double a : acceleration) moving |= a != 0.0;
  if (moving) {
    particles.addField(fields::wallAcceleration, Dim);
    const FieldView wallAcceleration = particles.field(fields::wallAcceleration);
    const ConstFieldView kind = std::as_const(particles).field(fields::kind);
    for (int i = 0; i < particles.numLocal(); ++i)
      for (int a = 0; a < Dim; ++a)
        wallAcceleration(i, a) = kind(i) != static_cast<double>(ParticleKind::Fluid) ? acceleration[a] : 0.0;
  }
  {
    const ConstFieldView x = std::as_const(particles).field(fields::position);
    const ConstFieldView kind = std::as_const(particles).field(fields::kind);
    const FieldView rho = particles.field(fields::density);
    const FieldView p = particles.field(fields::pressure);
    for (int i = 0; i < particles.numLocal(); ++i) {
      rho(i) = rho0;
      p(i) = kind(i) == static_cast<double>(ParticleKind::Fluid) ? exact(x, i) : -1e9;
    }
  }
  PressurePoissonSettings<Dim> s = settings<Dim>(0.0);
  s.gravity[Dim - 1] = -gravity;
  PressurePoisson<Dim> rows(s, sim.kernel());
  rows.prepare(particles, sim.domain().neighbors(), dt);
  applyBoundaryPressure(particles, sim.domain(), rows);
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const ConstFieldView p = std::as_const(particles).field(fields::pressure);
  double worst = 0.0, dry = 0.0;
  int wet = 0, boundary = 0;
  for (int b = 0; b < rows.numRows(); ++b) {
    if (rows.row(b) != PressureRow::Boundary) continue;
    ++boundary;
    int fluid = 0;
    rows.forEachBoundaryWeight(b, [&](int, double) { ++fluid; });
    if (fluid == 0) {
      dry = std::max(dry, std::abs(p(b)));  // no fluid in the support: P_b = 0
      continue;
    }
    ++wet;
    worst = std::max(worst, std::abs(p(b) - exact(x, b)));
  }
  const double scale = rho0 * gravity * height;
  worst = globalMax(*comm, worst) / scale;
  out << Dim << "D tank" << (moving ? ", walls accelerating" : "") << ": " << globalSum(*comm, wet) << " of "
      << globalSum(*comm, boundary)
      << " wall and dummy particles with fluid in the support; largest |P_b - rho0 (g - a).(x_b - x_s)| / "
         "(rho0 g H) "
      << worst << ", largest |P_b| of the others " << globalMax(*comm, dry) << "\n";
  TEST_COMPARE(globalSum(*comm, wet), >, 50);
  TEST_COMPARE(worst, <=, 1e-13);  // a weighted mean of ~50 terms of size rho0 g H
  TEST_EQUALITY_CONST(globalMax(*comm, dry), 0.0);
}

TEUCHOS_UNIT_TEST(PressurePoisson, BoundaryRowsExtrapolateHydrostatics2D)
{
  checkBoundaryRowsExtrapolateHydrostatics<2>(out, success);
}
TEUCHOS_UNIT_TEST(PressurePoisson, BoundaryRowsExtrapolateHydrostatics3D)
{
  checkBoundaryRowsExtrapolateHydrostatics<3>(out, success);
}
TEUCHOS_UNIT_TEST(PressurePoisson, BoundaryRowsOfAcceleratingWalls2D)
{
  checkBoundaryRowsExtrapolateHydrostatics<2>(out, success, {0.3 * 9.81, 0.5 * 9.81});
}
TEUCHOS_UNIT_TEST(PressurePoisson, BoundaryRowsOfAcceleratingWalls3D)
{
  checkBoundaryRowsExtrapolateHydrostatics<3>(out, success, {0.3 * 9.81, -0.2 * 9.81, 0.5 * 9.81});
}

}  // namespace
