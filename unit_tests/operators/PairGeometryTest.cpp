// The stored pair geometry (operators/PairGeometry.hpp) on perturbed lattice
// blocks built by the real scene code, open and periodic, 2D and 3D, at 1, 2
// and 3 ranks:
// - each stored pair is r_ij = x_i - x_j (the nearest image across a periodic
//   face, formed here from the box's period), |r_ij| and F(|r_ij|) of the
//   kernel, and a row holds exactly the list's candidates strictly inside the
//   support, in the list's order;
// - a NeighborLoop given the geometry visits the same pairs with the same
//   values, to the bit, as one without it (every visiting form, and a
//   selection), and so does the summation density;
// - once invalidated, the loop forms the values again from the moved
//   positions: a stale geometry is never read;
// - given the kind field, a wall row holds its fluid neighbours only, and
//   the loops and the density still give the plain loop's visits and bits.
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include <Teuchos_UnitTestHarness.hpp>

#include "operators/NeighborLoop.hpp"
#include "operators/OperatorsTestSupport.hpp"
#include "operators/PairGeometry.hpp"
#include "operators/SummationDensity.hpp"

namespace {
using namespace nami;
using namespace nami::testing;

constexpr double rho0 = 1000.0, eps = std::numeric_limits<double>::epsilon();

using Visit = std::tuple<int, double, double, double, double, double>;  // j, r_ij (up to 3), r, F or W

template <int Dim, class Loop>
std::vector<Visit> visitsOf(const Loop& loop, int i, int form, ConstFieldView kind)
{
  std::vector<Visit> v;
  const auto record = [&](int j, const double* rij, double r, double value) {
    v.emplace_back(j, rij[0], rij[1], Dim == 3 ? rij[Dim - 1] : 0.0, r, value);
  };
  const auto wall = [&](int j) { return kind(j) != static_cast<double>(ParticleKind::Fluid) || j % 3 == 0; };
  switch (form) {
    case 0:
      loop.forEachPair(i, record);
      break;
    case 1:
      loop.forEachPairAmong(i, wall, record);
      break;
    case 2:
      loop.forEachValueAmong(i, wall, record);
      break;
    case 4:
      loop.forEachPairAmong(i, FluidNeighbours{kind}, record);
      break;
    case 5:
      loop.forEachValueAmong(i, FluidNeighbours{kind}, record);
      break;
    default:
      loop.forEachPairWithValue(
          i, [&](int j, const double* rij, double r, double F, double W) { record(j, rij, r, F + 1e3 * W); });
  }
  return v;
}

template <int Dim>
void checkPairs(bool periodic, Teuchos::FancyOStream& out, bool& success)
{
  const double dx = Dim == 2 ? 0.05 : 0.1;
  auto sim = makeLatticeBlock<Dim>(Teuchos::DefaultComm<int>::getComm(), dx, rho0, periodic, 0.2);
  auto& particles = sim->particles();
  const auto& comm = *particles.comm();
  const auto& list = sim->domain().neighbors();
  const Kernel<Dim>& kernel = sim->kernel();
  const ConstFieldView x = std::as_const(particles).field(fields::position);
  const ConstFieldView kind = std::as_const(particles).field(fields::kind);
  const double support = kernel.support();

  PairGeometry<Dim> pairs;
  TEST_ASSERT(!pairs.current());
  pairs.compute(list, x, kernel);
  TEST_ASSERT(pairs.current());
  TEST_EQUALITY(pairs.numRows(), particles.numOwned());

  // Each row against the list's candidates, formed here.
  int wrongGeometry = 0, wrongCount = 0, outside = 0;
  std::size_t inside = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    std::vector<std::tuple<int, double, double, double>> expected;  // j, r_ij[0], r_ij[last], r
    list.forEachNeighbor(i, [&](int j) {
      double rij[Dim], r2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        rij[a] = x(i, a) - x(j, a);
        if (periodic) rij[a] -= std::round(rij[a]);  // the unit box's period
        r2 += rij[a] * rij[a];
      }
      if (std::sqrt(r2) < support) expected.emplace_back(j, rij[0], rij[Dim - 1], std::sqrt(r2));
    });
    std::size_t k = 0;
    pairs.forEachPair(i, [&](const auto& p) {
      outside += !(p.r < support);
      if (k < expected.size()) {
        const auto& [j, r0, rl, r] = expected[k];
        const double tolerance = 8 * eps * support;
        wrongGeometry +=
            p.j != j || std::abs(p.rij[0] - r0) > tolerance || std::abs(p.rij[Dim - 1] - rl) > tolerance ||
            std::abs(p.r - r) > tolerance ||
            std::abs(p.gradientFactor - kernel.gradientFactor(r)) > 1e-12 * std::abs(kernel.gradientFactor(0.0));
      }
      ++k;
    });
    wrongCount += k != expected.size();
    inside += expected.size();
  }
  TEST_EQUALITY_CONST(globalSum(comm, wrongGeometry), 0);
  TEST_EQUALITY_CONST(globalSum(comm, wrongCount), 0);
  TEST_EQUALITY_CONST(globalSum(comm, outside), 0);
  TEST_EQUALITY(pairs.numPairs(), inside);
  TEST_ASSERT(inside > 0 && inside < list.numPairs());  // the skin holds candidates outside the support

  // The loops and the density, with and without the geometry: the same bits.
  const NeighborLoop<Dim> plain(list, x, kernel);
  const NeighborLoop<Dim> stored(list, x, kernel, &pairs);
  int differ = 0;
  for (int i = 0; i < particles.numOwned(); ++i)
    for (int form = 0; form < 4; ++form)
      differ += visitsOf<Dim>(plain, i, form, kind) != visitsOf<Dim>(stored, i, form, kind);
  TEST_EQUALITY_CONST(globalSum(comm, differ), 0);

  computeSummationDensity(particles, list, kernel, DensityRows::All);
  const std::vector<double> density(particles.field(fields::density).data,
                                    particles.field(fields::density).data + particles.numOwned());
  particles.field(fields::density)(0) = 0.0;
  computeSummationDensity(particles, list, kernel, DensityRows::All, &pairs);
  int densityDiffers = 0;
  for (int i = 0; i < particles.numOwned(); ++i) densityDiffers += particles.field(fields::density)(i) != density[i];
  TEST_EQUALITY_CONST(globalSum(comm, densityDiffers), 0);

  // Moved positions and an invalidated geometry: the loop forms the new values.
  {
    const FieldView xm = particles.field(fields::position);
    for (int i = 0; i < particles.numLocal(); ++i) xm(i, 0) += 0.01 * dx * ((particles.id(i) % 7) - 3.0);
  }
  pairs.invalidate();
  int staleRead = 0, moved = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    staleRead += visitsOf<Dim>(plain, i, 0, kind) != visitsOf<Dim>(stored, i, 0, kind);
    std::vector<Visit> old;
    pairs.forEachPair(i, [&](const auto& p) { old.emplace_back(p.j, p.rij[0], p.rij[1], 0.0, p.r, 0.0); });
    moved += !old.empty() && std::get<4>(old.front()) != std::get<4>(visitsOf<Dim>(plain, i, 0, kind).front());
  }
  TEST_EQUALITY_CONST(globalSum(comm, staleRead), 0);
  TEST_ASSERT(globalSum(comm, moved) > 0);  // the move changed the distances the stale rows hold

  pairs.release();
  TEST_ASSERT(!pairs.current());
  TEST_EQUALITY(pairs.numPairs(), 0u);

  // Every fifth particle a wall, and the kind field given: a wall row holds
  // its fluid neighbours only. A FluidNeighbours selection reads it, every
  // other form forms the row from the list, so each loop visits what the
  // plain loop visits, and the density is the same, over all rows or fluid.
  {
    const FieldView k = particles.field(fields::kind);
    for (int i = 0; i < particles.numOwned(); ++i)
      if (particles.id(i) % 5 == 0) k(i) = static_cast<double>(ParticleKind::Wall);
    sim->domain().updateGhosts({fields::kind});
  }
  PairGeometry<Dim> all, mixed;
  all.compute(list, x, kernel);
  mixed.compute(list, x, kernel, kind);
  TEST_ASSERT(all.holdsEveryRow() && !mixed.holdsEveryRow());
  TEST_ASSERT(mixed.numPairs() < all.numPairs());
  const FluidNeighbours isFluid{kind};
  int wrongRows = 0, wallRows = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    const bool wallRow = !isFluid(i);
    wallRows += wallRow;
    std::size_t stored = 0, fluidNeighbours = 0;
    int nonFluid = 0;
    mixed.forEachPair(i, [&](const auto& p) {
      ++stored;
      nonFluid += !isFluid(p.j);
    });
    plain.forEachPairAmong(i, isFluid, [&](int, const double*, double, double) { ++fluidNeighbours; });
    wrongRows += mixed.holdsEveryNeighbour(i) == wallRow || (wallRow && (nonFluid > 0 || stored != fluidNeighbours));
  }
  TEST_EQUALITY_CONST(globalSum(comm, wrongRows), 0);
  TEST_ASSERT(globalSum(comm, wallRows) > 0);
  const NeighborLoop<Dim> mixedLoop(list, x, kernel, &mixed);
  int mixedDiffer = 0;
  for (int i = 0; i < particles.numOwned(); ++i)
    for (int form = 0; form < 6; ++form)
      mixedDiffer += visitsOf<Dim>(plain, i, form, kind) != visitsOf<Dim>(mixedLoop, i, form, kind);
  TEST_EQUALITY_CONST(globalSum(comm, mixedDiffer), 0);
  for (const DensityRows rows : {DensityRows::All, DensityRows::Fluid}) {
    computeSummationDensity(particles, list, kernel, rows);
    const std::vector<double> expected(particles.field(fields::density).data,
                                       particles.field(fields::density).data + particles.numOwned());
    for (int i = 0; i < particles.numOwned(); ++i) particles.field(fields::density)(i) = -1.0;
    computeSummationDensity(particles, list, kernel, rows, &mixed);
    int wrong = 0;
    for (int i = 0; i < particles.numOwned(); ++i)
      wrong += (rows == DensityRows::All || isFluid(i)) && particles.field(fields::density)(i) != expected[i];
    TEST_EQUALITY_CONST(globalSum(comm, wrong), 0);
  }
}

TEUCHOS_UNIT_TEST(PairGeometry, OpenBlock2D)
{
  checkPairs<2>(false, out, success);
}
TEUCHOS_UNIT_TEST(PairGeometry, PeriodicBlock2D)
{
  checkPairs<2>(true, out, success);
}
TEUCHOS_UNIT_TEST(PairGeometry, OpenBlock3D)
{
  checkPairs<3>(false, out, success);
}
TEUCHOS_UNIT_TEST(PairGeometry, PeriodicBlock3D)
{
  checkPairs<3>(true, out, success);
}

}  // namespace
