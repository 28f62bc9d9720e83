// Fickian particle shifting (operators/ParticleShifting.hpp) on lattice blocks
// built by the real scene code, at 1, 2 and 3 ranks:
//  - a uniform periodic lattice is not shifted (to round-off), in 2D and 3D;
//  - a perturbed periodic lattice becomes more uniform: the spread of the
//    summation density (computed apart, by computeSummationDensity) and the
//    closest pair both improve;
//  - the Taylor correction is old + dr . grad to round-off, with the gradient
//    summed apart, and carries most of a linear velocity and pressure field's
//    change to the shifted positions, in 2D and 3D;
//  - at a flat free surface no particle moves (away from the corners),
//    although the concentration gradient (summed here apart) would push the
//    second row outward, and on a perturbed block the surface particles stay
//    where they are;
//  - with Near Surface = None, no particle with a surface particle in its
//    support moves either, and the interior ones do;
//  - the shifted positions, velocities and pressures are identical to the bit
//    to the same shifts on one rank.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "core/Kernel.hpp"
#include "operators/NeighborLoop.hpp"
#include "operators/OperatorsTestSupport.hpp"
#include "operators/ParticleShifting.hpp"
#include "operators/SummationDensity.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace {
using namespace nami;
using CommPtr = Teuchos::RCP<const Teuchos::Comm<int>>;

constexpr double rho0 = 1000.0, beta = 0.95, coefficient = 2.0, cfl = 0.1;
constexpr double fluid = static_cast<double>(ParticleKind::Fluid);

/// The unit-box lattice block of the operator tests (OperatorsTestSupport.hpp).
template <int Dim>
std::unique_ptr<Simulation<Dim>> makeBlock(const CommPtr& comm, double dx, bool periodic, double amplitude)
{
  return testing::makeLatticeBlock<Dim>(comm, dx, rho0, periodic, amplitude);
}

/// What ProjectionStep does before a shift: the list checked against the
/// current positions (rebuilt if needed), ghosts refreshed, summation density.
template <int Dim>
void refresh(Simulation<Dim>& sim)
{
  if (sim.domain().needsRebuild())
    sim.domain().rebuild();
  else
    sim.domain().updateGhosts({fields::position, fields::velocity, fields::pressure});
  computeSummationDensity(sim.particles(), sim.domain().neighbors(), sim.kernel());
  sim.domain().updateGhosts({fields::density});
}

template <int Dim>
FickianShiftParameters parametersOf(const Simulation<Dim>& sim, double dx, bool surface,
                                    NearSurfaceShift nearSurface = NearSurfaceShift::Tangential)
{
  FickianShiftParameters p;
  p.coefficient = coefficient;
  p.nearSurface = nearSurface;
  p.spacing = dx;
  p.referenceDensity = rho0;
  p.surfaceDensity = surface ? beta * rho0 : 0.0;
  p.gradientScale = 1.0 / latticeGradientMoment(sim.kernel(), dx);
  return p;
}

/// One shift with the time step of the CFL rule at speed `speed`.
template <int Dim>
ShiftReport shiftOnce(Simulation<Dim>& sim, double dx, bool surface, double speed,
                      NearSurfaceShift nearSurface = NearSurfaceShift::Tangential)
{
  refresh(sim);
  const NeighborLoop<Dim> loop(sim.domain().neighbors(), std::as_const(sim.particles()).field(fields::position),
                               sim.kernel());
  const double dt = cfl * sim.kernel().smoothingLength() / speed;
  return applyFickianShift(sim.particles(), loop, parametersOf(sim, dx, surface, nearSurface), dt);
}

/// Every particle's `components` values of a field, by ID, on every rank.
template <int Dim>
std::vector<double> byId(const ParticleSet<Dim>& particles, const std::string& name, int components)
{
  const auto total = static_cast<int>(particles.numGlobal());
  std::vector<double> mine(static_cast<std::size_t>(total) * components, 0.0), all(mine.size(), 0.0);
  const ConstFieldView f = particles.field(name);
  for (int i = 0; i < particles.numOwned(); ++i)
    for (int c = 0; c < components; ++c) mine[particles.id(i) * components + c] = f(i, c);
  // Each ID is owned once and the rest are zeros, so the sum is an exact gather.
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, static_cast<int>(mine.size()), mine.data(), all.data());
  return all;
}

double globalMax(const Teuchos::Comm<int>& comm, double v)
{
  double g = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, v, Teuchos::outArg(g));
  return g;
}

int globalSum(const Teuchos::Comm<int>& comm, int v)
{
  int g = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, v, Teuchos::outArg(g));
  return g;
}

template <int Dim>
void setUniformVelocity(ParticleSet<Dim>& particles, double speed)
{
  const FieldView u = particles.field(fields::velocity);
  for (int i = 0; i < particles.numLocal(); ++i)
    for (int a = 0; a < Dim; ++a) u(i, a) = speed * (a == 0 ? 0.8 : 0.6 / std::sqrt(Dim - 1.0));
}

// Uniform periodic lattice: no shift, velocity untouched.
template <int Dim>
void checkLatticeNotShifted(double dx, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto sim = makeBlock<Dim>(comm, dx, true, 0.0);
  setUniformVelocity(sim->particles(), 1.0);
  const auto before = byId(sim->particles(), fields::position, Dim);
  const ShiftReport report = shiftOnce(*sim, dx, false, 1.0);
  const auto after = byId(sim->particles(), fields::position, Dim);
  double worst = 0.0;
  for (std::size_t k = 0; k < before.size(); ++k) worst = std::max(worst, std::abs(after[k] - before[k]));
  out << Dim << "D lattice, " << sim->particles().numGlobal() << " particles: largest shift / dx " << worst / dx
      << ", U " << report.speed << "\n";
  TEST_COMPARE(worst, <=, 1e-12 * dx);
  TEST_FLOATING_EQUALITY(report.speed, 1.0, 1e-14);
}

TEUCHOS_UNIT_TEST(ParticleShifting, UniformPeriodicLatticeIsNotShifted2D)
{
  checkLatticeNotShifted<2>(0.02, out, success);
}
TEUCHOS_UNIT_TEST(ParticleShifting, UniformPeriodicLatticeIsNotShifted3D)
{
  checkLatticeNotShifted<3>(0.0625, out, success);
}

/// Relative standard deviation of the fluid's summation density and the
/// closest pair / dx, over all ranks.
template <int Dim>
std::pair<double, double> uniformity(Simulation<Dim>& sim, double dx)
{
  refresh(sim);
  const auto& particles = std::as_const(sim.particles());
  const ConstFieldView rho = particles.field(fields::density);
  double sum = 0.0, sum2 = 0.0;
  double closest2 = std::numeric_limits<double>::infinity();
  const NeighborLoop<Dim> loop(sim.domain().neighbors(), particles.field(fields::position), sim.kernel());
  for (int i = 0; i < particles.numOwned(); ++i) {
    const double d = rho(i) / rho0 - 1.0;
    sum += d;
    sum2 += d * d;
    loop.forEachPair(i, [&](int, const double*, double r, double) { closest2 = std::min(closest2, r * r); });
  }
  const auto& comm = *particles.comm();
  double sums[2] = {sum, sum2}, all[2] = {0.0, 0.0};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 2, sums, all);
  const double n = static_cast<double>(particles.numGlobal());
  const double mean = all[0] / n;
  double closestAll = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, closest2, Teuchos::outArg(closestAll));
  return {std::sqrt(std::max(all[1] / n - mean * mean, 0.0)), std::sqrt(closestAll) / dx};
}

TEUCHOS_UNIT_TEST(ParticleShifting, PerturbedLatticeBecomesMoreUniform)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = 0.02;
  auto sim = makeBlock<2>(comm, dx, true, 0.25);
  setUniformVelocity(sim->particles(), 1.0);
  const auto [spread0, closest0] = uniformity(*sim, dx);
  ShiftReport report;
  const int steps = 20;
  for (int s = 0; s < steps; ++s) report = shiftOnce(*sim, dx, false, 1.0);
  const auto [spread, closest] = uniformity(*sim, dx);
  out << "density spread " << spread0 << " -> " << spread << " after " << steps << " shifts, closest pair / dx "
      << closest0 << " -> " << closest << "; last shift: largest / dx " << globalMax(*comm, report.largest) / dx
      << ", capped " << globalSum(*comm, report.capped) << "\n";
  // Perturbed by up to 0.25 dx per axis the spread is a few per cent, the closest pair 0.5-0.6 dx.
  TEST_COMPARE(spread0, >, 0.01);
  TEST_COMPARE(spread, <, 0.25 * spread0);
  TEST_COMPARE(closest, >, closest0 + 0.1);
}

// A linear velocity and pressure on a block with free surfaces, perturbed by
// 0.1 dx (more would take interior particles for surface, rho < beta rho0).
// After a shift (1) every particle's new u and p are the old ones plus
// dr . grad, with the lattice-normalised difference gradient summed here apart
// before the shift, to round-off; (2) against the linear field at the new
// position, that leaves a small part of the change |G| |dr| the shift would
// otherwise have left, inside the fluid and near the surface; (3) the surface
// particles did not move.
template <int Dim>
void checkLinearFieldCarried(double dx, Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto sim = makeBlock<Dim>(comm, dx, false, 0.1);
  auto& particles = sim->particles();
  const double G[3][3] = {{0.3, -1.1, 0.4}, {0.9, 0.5, -0.2}, {-0.6, 0.7, 0.1}};
  const double c[3] = {0.2, -0.4, 0.3};
  const double g[3] = {-250.0, 120.0, 80.0}, p0 = 35.0;
  const auto velocityAt = [&](const double* x, int a) {
    double v = c[a];
    for (int b = 0; b < Dim; ++b) v += G[a][b] * x[b];
    return v;
  };
  const auto pressureAt = [&](const double* x) {
    double v = p0;
    for (int b = 0; b < Dim; ++b) v += g[b] * x[b];
    return v;
  };
  {
    const ConstFieldView x = std::as_const(particles).field(fields::position);
    const FieldView u = particles.field(fields::velocity);
    const FieldView p = particles.field(fields::pressure);
    for (int i = 0; i < particles.numOwned(); ++i) {
      double xi[Dim];
      for (int a = 0; a < Dim; ++a) xi[a] = x(i, a);
      for (int a = 0; a < Dim; ++a) u(i, a) = velocityAt(xi, a);
      p(i) = pressureAt(xi);
    }
  }
  refresh(*sim);
  // By ID: the class (2 surface, 1 a surface particle in the support, 0
  // interior) and the gradients g sum_j V_j (phi_j - phi_i) grad_i W_ij.
  const auto total = static_cast<std::size_t>(particles.numGlobal());
  const std::size_t width = 1 + Dim * Dim + Dim;
  std::vector<double> mine(total * width, 0.0), byIdState(mine.size());
  {
    const ConstFieldView rho = std::as_const(particles).field(fields::density);
    const ConstFieldView mass = std::as_const(particles).field(fields::mass);
    const ConstFieldView u = std::as_const(particles).field(fields::velocity);
    const ConstFieldView p = std::as_const(particles).field(fields::pressure);
    const NeighborLoop<Dim> loop(sim->domain().neighbors(), std::as_const(particles).field(fields::position),
                                 sim->kernel());
    const double scale = 1.0 / latticeGradientMoment(sim->kernel(), dx);
    for (int i = 0; i < particles.numOwned(); ++i) {
      double* row = &mine[particles.id(i) * width];
      bool near = false;
      loop.forEachPair(i, [&](int j, const double* rij, double, double F) {
        near = near || rho(j) < beta * rho0;
        const double v = scale * mass(j) / rho(j) * F;
        for (int b = 0; b < Dim; ++b) {
          for (int a = 0; a < Dim; ++a) row[1 + a * Dim + b] += v * (u(j, a) - u(i, a)) * rij[b];
          row[1 + Dim * Dim + b] += v * (p(j) - p(i)) * rij[b];
        }
      });
      row[0] = rho(i) < beta * rho0 ? 2.0 : near ? 1.0 : 0.0;
    }
  }
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, static_cast<int>(mine.size()), mine.data(), byIdState.data());
  const auto before = byId(particles, fields::position, Dim);
  const auto uBefore = byId(particles, fields::velocity, Dim);
  const auto pBefore = byId(particles, fields::pressure, 1);
  const ShiftReport report = shiftOnce(*sim, dx, true, 1.0);
  const auto after = byId(particles, fields::position, Dim);
  const auto u = byId(particles, fields::velocity, Dim);
  const auto p = byId(particles, fields::pressure, 1);

  double normG = 0.0, normg = 0.0;
  for (int a = 0; a < Dim; ++a) {
    normg += g[a] * g[a];
    for (int b = 0; b < Dim; ++b) normG += G[a][b] * G[a][b];
  }
  normG = std::sqrt(normG);
  normg = std::sqrt(normg);
  double taylorU = 0.0, taylorP = 0.0, largest = 0.0, surfaceMoved = 0.0;
  double residualU[2] = {0.0, 0.0}, residualP[2] = {0.0, 0.0};  // interior, near-surface
  int count[3] = {0, 0, 0};
  for (std::size_t id = 0; id < total; ++id) {
    const double* row = &byIdState[id * width];
    const int k = static_cast<int>(row[0]);
    ++count[k];
    double dr[Dim], d2 = 0.0;
    for (int a = 0; a < Dim; ++a) {
      dr[a] = after[id * Dim + a] - before[id * Dim + a];
      d2 += dr[a] * dr[a];
    }
    largest = std::max(largest, std::sqrt(d2));
    if (k == 2) surfaceMoved = std::max(surfaceMoved, std::sqrt(d2));
    double errorU2 = 0.0, predictedP = pBefore[id];
    for (int a = 0; a < Dim; ++a) {
      double predicted = uBefore[id * Dim + a];
      for (int b = 0; b < Dim; ++b) predicted += row[1 + a * Dim + b] * dr[b];
      taylorU = std::max(taylorU, std::abs(u[id * Dim + a] - predicted));
      predictedP += row[1 + Dim * Dim + a] * dr[a];
      const double e = u[id * Dim + a] - velocityAt(&after[id * Dim], a);
      errorU2 += e * e;
    }
    taylorP = std::max(taylorP, std::abs(p[id] - predictedP));
    if (k < 2 && d2 > 0.0) {
      residualU[k] = std::max(residualU[k], std::sqrt(errorU2 / d2) / normG);
      residualP[k] = std::max(residualP[k], std::abs(p[id] - pressureAt(&after[id * Dim])) / std::sqrt(d2) / normg);
    }
  }
  const int shifted = globalSum(*comm, report.shifted), tangential = globalSum(*comm, report.tangential);
  out << Dim << "D: " << count[0] << " interior, " << count[1] << " near-surface, " << count[2]
      << " surface particles; " << shifted << " shifted (" << tangential << " along the surface), largest / dx "
      << largest / dx << ", of a surface particle " << surfaceMoved << "; u, p against old + dr . grad: " << taylorU
      << " m/s, " << taylorP << " Pa; left of the change against the linear field, interior: u " << residualU[0]
      << ", p " << residualP[0] << ", near the surface: u " << residualU[1] << ", p " << residualP[1] << "\n";
  TEST_COMPARE(count[0], >, 500);
  TEST_COMPARE(shifted, >, particles.numGlobal() / 2);
  TEST_COMPARE(tangential, >, 0);
  TEST_COMPARE(largest, >, 1e-2 * dx);  // |G| |dr| far above the round-off tolerances below
  TEST_COMPARE(count[2], >, 0);
  TEST_EQUALITY_CONST(surfaceMoved, 0.0);
  TEST_COMPARE(taylorU, <=, 1e-14);  // |u| ~ 1 m/s
  TEST_COMPARE(taylorP, <=, 1e-11);  // |p| ~ 300 Pa
  // Measured, u and p: interior 0.058, 0.061 (2D) and 0.034, 0.046 (3D), the
  // disorder; near the surface 0.11, 0.16 and 0.17, 0.20, the truncated
  // support. Bounds 1.5 times the larger, rounded up.
  TEST_COMPARE(residualU[0], <, 0.095);
  TEST_COMPARE(residualP[0], <, 0.095);
  TEST_COMPARE(residualU[1], <, 0.3);
  TEST_COMPARE(residualP[1], <, 0.3);
}

TEUCHOS_UNIT_TEST(ParticleShifting, TaylorCorrectionCarriesLinearFields2D)
{
  checkLinearFieldCarried<2>(0.02, out, success);
}
TEUCHOS_UNIT_TEST(ParticleShifting, TaylorCorrectionCarriesLinearFields3D)
{
  checkLinearFieldCarried<3>(0.0625, out, success);
}

// A lattice block with free surfaces all round: farther than two supports from
// the corners nothing moves. Without the surface rules the second row would:
// its concentration gradient, summed here apart, is about 0.1 / h.
TEUCHOS_UNIT_TEST(ParticleShifting, FlatFreeSurfaceIsNotShifted)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = 0.02;
  auto sim = makeBlock<2>(comm, dx, false, 0.0);
  setUniformVelocity(sim->particles(), 1.0);
  refresh(*sim);
  const auto& particles = std::as_const(sim->particles());
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView mass = particles.field(fields::mass);
  const double support = sim->kernel().support();
  // Near a corner the surface particles (the corner's diagonal too) turn the
  // normal, so particles there do move along it: two supports from each face.
  const auto nearEdge = [&](double v) { return std::min(v, 1.0 - v) < 2.0 * support; };
  // The second row from the bottom, mid-way along: sum_j V_j grad_i W_ij.
  double gradient = 0.0;
  int secondRow = 0;
  const NeighborLoop<2> loop(sim->domain().neighbors(), x, sim->kernel());
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (std::abs(x(i, 1) - 1.5 * dx) > 0.1 * dx || nearEdge(x(i, 0))) continue;
    ++secondRow;
    double g = 0.0;
    loop.forEachPair(i, [&](int j, const double* rij, double, double F) { g += mass(j) / rho0 * rij[1] * F; });
    gradient = std::max(gradient, std::abs(g));
  }
  gradient = globalMax(*comm, gradient);
  const auto before = byId(sim->particles(), fields::position, 2);
  const ShiftReport report = shiftOnce(*sim, dx, true, 1.0);
  const auto after = byId(sim->particles(), fields::position, 2);
  double worst = 0.0, corner = 0.0;
  for (std::size_t id = 0; id < after.size() / 2; ++id) {
    const double d = std::hypot(after[2 * id] - before[2 * id], after[2 * id + 1] - before[2 * id + 1]);
    if (nearEdge(before[2 * id]) && nearEdge(before[2 * id + 1]))
      corner = std::max(corner, d);
    else
      worst = std::max(worst, d);
  }
  const double h = sim->kernel().smoothingLength();
  const double unrestricted = coefficient * h * (cfl * h) * gradient;  // D |grad C| without the rules
  out << "second-row |grad C| " << gradient << " 1/m (h = " << h << " m, " << globalSum(*comm, secondRow)
      << " particles), which would shift them by " << unrestricted / dx << " dx; largest shift away from corners "
      << worst / dx << " dx, near corners " << corner / dx << " dx; " << globalSum(*comm, report.tangential)
      << " near-surface particles\n";
  TEST_COMPARE(globalSum(*comm, secondRow), >, 10);
  TEST_COMPARE(unrestricted, >, 1e-3 * dx);
  TEST_COMPARE(worst, <=, 1e-12 * dx);
  TEST_COMPARE(globalSum(*comm, report.tangential), >, 0);
}

// Near Surface = None on a block with free surfaces, perturbed by 0.1 dx:
// neither a surface particle nor one with a surface particle in its support
// (both classified here apart, from the summation density) moves, and the
// interior particles do.
TEUCHOS_UNIT_TEST(ParticleShifting, NearSurfaceParticlesStayWithNone)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double dx = 0.02;
  auto sim = makeBlock<2>(comm, dx, false, 0.1);
  setUniformVelocity(sim->particles(), 1.0);
  refresh(*sim);
  const auto& particles = std::as_const(sim->particles());
  const ConstFieldView x = particles.field(fields::position);
  const ConstFieldView rho = particles.field(fields::density);
  const ConstFieldView kind = particles.field(fields::kind);
  const auto isSurface = [&](int j) { return kind(j) == fluid && rho(j) < beta * rho0; };
  std::vector<double> mine(static_cast<std::size_t>(particles.numGlobal()), 0.0), near(mine.size(), 0.0);
  const NeighborLoop<2> loop(sim->domain().neighbors(), x, sim->kernel());
  for (int i = 0; i < particles.numOwned(); ++i) {
    bool seen = isSurface(i);
    loop.forEachPair(i, [&](int j, const double*, double, double) { seen = seen || isSurface(j); });
    mine[particles.id(i)] = seen ? 1.0 : 0.0;
  }
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, static_cast<int>(mine.size()), mine.data(), near.data());
  const auto before = byId(sim->particles(), fields::position, 2);
  const ShiftReport report = shiftOnce(*sim, dx, true, 1.0, NearSurfaceShift::None);
  const auto after = byId(sim->particles(), fields::position, 2);
  double nearMoved = 0.0, interiorMoved = 0.0;
  int nearCount = 0, interiorCount = 0;
  for (std::size_t id = 0; id < near.size(); ++id) {
    const double d = std::hypot(after[2 * id] - before[2 * id], after[2 * id + 1] - before[2 * id + 1]);
    if (near[id] != 0.0) {
      ++nearCount;
      nearMoved = std::max(nearMoved, d);
    } else {
      ++interiorCount;
      interiorMoved = std::max(interiorMoved, d);
    }
  }
  out << nearCount << " surface and near-surface particles, largest shift " << nearMoved / dx << " dx; "
      << interiorCount << " interior, largest shift " << interiorMoved / dx << " dx; "
      << globalSum(*comm, report.shifted) << " shifted, " << globalSum(*comm, report.tangential) << " tangentially\n";
  TEST_COMPARE(nearCount, >, 100);
  TEST_COMPARE(interiorCount, >, 100);
  TEST_EQUALITY_CONST(nearMoved, 0.0);
  TEST_COMPARE(interiorMoved, >, 1e-3 * dx);
  TEST_EQUALITY_CONST(globalSum(*comm, report.tangential), 0);
  TEST_EQUALITY(globalSum(*comm, report.shifted), interiorCount);
}

// Ten shifts of a perturbed periodic lattice carrying a Taylor-Green field and
// pressure, distributed and on rank 0 alone: the same bits.
std::vector<std::vector<double>> shiftedState(const CommPtr& comm)
{
  const double dx = 0.02;
  auto sim = makeBlock<2>(comm, dx, true, 0.25);
  auto& particles = sim->particles();
  const double k = 2.0 * std::acos(-1.0);
  {
    const ConstFieldView x = std::as_const(particles).field(fields::position);
    const FieldView u = particles.field(fields::velocity);
    const FieldView p = particles.field(fields::pressure);
    for (int i = 0; i < particles.numOwned(); ++i) {
      u(i, 0) = -std::cos(k * x(i, 0)) * std::sin(k * x(i, 1));
      u(i, 1) = std::sin(k * x(i, 0)) * std::cos(k * x(i, 1));
      p(i) = -250.0 * (std::cos(2.0 * k * x(i, 0)) + std::cos(2.0 * k * x(i, 1)));
    }
  }
  const auto start = byId(particles, fields::position, 2);
  for (int s = 0; s < 10; ++s) shiftOnce(*sim, dx, false, 1.0);
  auto end = byId(particles, fields::position, 2);
  double moved = 0.0;  // the shifts did move the particles
  for (std::size_t k = 0; k < end.size(); ++k) moved = std::max(moved, std::abs(end[k] - start[k]));
  return {std::move(end), byId(particles, fields::velocity, 2), byId(particles, fields::pressure, 1), {moved / dx}};
}

TEUCHOS_UNIT_TEST(ParticleShifting, BitwiseAcrossRankCounts)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const auto distributed = shiftedState(comm);
  auto alone = comm->split(comm->getRank() == 0 ? 0 : 1, comm->getRank());
  std::vector<std::vector<double>> serial;
  if (comm->getRank() == 0) serial = shiftedState(alone);
  const char* names[] = {"position", "velocity", "pressure", "largest displacement / dx"};
  for (std::size_t f = 0; f < distributed.size(); ++f) {
    std::vector<double> reference = comm->getRank() == 0 ? serial[f] : std::vector<double>(distributed[f].size());
    Teuchos::broadcast(*comm, 0, static_cast<int>(reference.size()), reference.data());
    int differ = 0;
    for (std::size_t k = 0; k < reference.size(); ++k)
      if (std::memcmp(&reference[k], &distributed[f][k], sizeof(double)) != 0) ++differ;
    out << "ranks " << comm->getSize() << ": " << names[f] << " values differing from 1 rank: " << differ << "\n";
    TEST_EQUALITY_CONST(differ, 0);
  }
  out << "largest displacement over the 10 shifts: " << distributed.back()[0] << " dx\n";
  TEST_COMPARE(distributed.back()[0], >, 0.05);
}

}  // namespace
