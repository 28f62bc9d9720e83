// The position-divergence free-surface detector (operators/FreeSurface.hpp)
// on lattice blocks built by the real scene code, 2D and 3D, at 1, 2 and 3
// ranks, against the cases issue 15 names:
//   - a block perturbed by 0.2 dx: no particle deeper than the kernel
//     support is marked (the density detector at beta = 0.95 marks hundreds
//     of them: printed, and required, so that the case is one that tells the
//     detectors apart);
//   - the unperturbed block: every particle of its outer layer is marked,
//     and none deeper than the support;
//   - a film two particles thick: every particle is marked.
// And the equation where it is computed: on the lattice, (div r)_i of an
// interior particle is Dim to rounding (the scale 1/M takes the lattice
// moment out), summed here apart from the code.
#include <cmath>
#include <memory>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "operators/FreeSurface.hpp"
#include "operators/NeighborLoop.hpp"
#include "operators/OperatorsTestSupport.hpp"
#include "operators/PressureGradient.hpp"

namespace {
using namespace nami;
using namespace nami::testing;

constexpr double rho0 = 1000.0, ratio = 0.75;

/// Distance of local particle i from the nearest face of [0, 1]^(Dim-1) x [0, height].
template <int Dim>
double depth(const ParticleSet<Dim>& particles, int i, double height)
{
  const ConstFieldView x = particles.field(fields::position);
  double d = std::min(x(i, Dim - 1), height - x(i, Dim - 1));
  for (int a = 0; a < Dim - 1; ++a) d = std::min({d, x(i, a), 1.0 - x(i, a)});
  return d;
}

struct Counts {
  long particles = 0, interior = 0, interiorMarked = 0, interiorDense = 0, outer = 0, outerMarked = 0;
  double worstInteriorDivergence = 0.0;  // |div r - Dim| on the unperturbed lattice
};

template <int Dim>
Counts detect(double dx, double height, double amplitude)
{
  auto sim = makeLatticeBlock<Dim>(Teuchos::DefaultComm<int>::getComm(), dx, rho0, false, amplitude, height);
  auto& particles = sim->particles();
  const double scale = 1.0 / latticeGradientMoment(sim->kernel(), dx);
  const NeighborLoop<Dim> loop(sim->domain().neighbors(), std::as_const(particles).field(fields::position),
                               sim->kernel());
  const long marked = markFreeSurface(particles, loop, ratio, scale, rho0);
  const ConstFieldView mark = std::as_const(particles).field(fields::freeSurface);
  const ConstFieldView rho = std::as_const(particles).field(fields::density);
  const double support = sim->kernel().support();
  Counts c;
  long check = 0;
  for (int i = 0; i < particles.numOwned(); ++i) {
    ++c.particles;
    check += mark(i) != 0.0;
    const double d = depth(particles, i, height);
    if (d > support) {
      ++c.interior;
      c.interiorMarked += mark(i) != 0.0;
      c.interiorDense += rho(i) < 0.95 * rho0;
      c.worstInteriorDivergence =
          std::max(c.worstInteriorDivergence, std::abs(positionDivergence(particles, loop, i, scale, rho0) - Dim));
    }
    if (d < 0.5 * dx + amplitude * dx + 1e-12) {
      ++c.outer;
      c.outerMarked += mark(i) != 0.0;
    }
  }
  const auto& comm = *particles.comm();
  long mine[7] = {c.particles, c.interior, c.interiorMarked, c.interiorDense, c.outer, c.outerMarked, check - marked};
  long all[7];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 7, mine, all);
  Counts g{all[0], all[1], all[2], all[3], all[4], all[5], 0.0};
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, c.worstInteriorDivergence, Teuchos::outArg(g.worstInteriorDivergence));
  if (all[6] != 0) g.particles = -1;  // the returned count disagrees with the field
  return g;
}

template <int Dim>
void checkPerturbedBlock(double dx, Teuchos::FancyOStream& out, bool& success)
{
  const Counts c = detect<Dim>(dx, 1.0, 0.2);
  out << Dim << "D block perturbed by 0.2 dx, " << c.particles << " particles: " << c.interior
      << " deeper than the support, of which marked by div r " << c.interiorMarked << ", below 0.95 rho0 "
      << c.interiorDense << "\n";
  TEST_COMPARE(c.particles, >, 0);
  TEST_COMPARE(c.interior, >, 100);
  TEST_EQUALITY(c.interiorMarked, 0);
  TEST_COMPARE(c.interiorDense, >, 0);
}

template <int Dim>
void checkFlatSurface(double dx, Teuchos::FancyOStream& out, bool& success)
{
  const Counts c = detect<Dim>(dx, 1.0, 0.0);
  out << Dim << "D lattice block, " << c.particles << " particles: outer layer " << c.outer << ", marked "
      << c.outerMarked << "; deeper than the support " << c.interior << ", marked " << c.interiorMarked
      << ", largest |div r - Dim| there " << c.worstInteriorDivergence << "\n";
  TEST_COMPARE(c.outer, >, 0);
  TEST_EQUALITY(c.outerMarked, c.outer);
  TEST_EQUALITY(c.interiorMarked, 0);
  TEST_COMPARE(c.worstInteriorDivergence, <=, 1e-12);
}

template <int Dim>
void checkThinFilm(double dx, Teuchos::FancyOStream& out, bool& success)
{
  const Counts c = detect<Dim>(dx, 2.0 * dx, 0.0);
  // Every particle of a two-layer film lies in its outer layer.
  out << Dim << "D film two particles thick, " << c.particles << " particles, marked " << c.outerMarked << "\n";
  TEST_COMPARE(c.particles, >, 0);
  TEST_EQUALITY(c.outer, c.particles);
  TEST_EQUALITY(c.outerMarked, c.particles);
}

TEUCHOS_UNIT_TEST(FreeSurface, PerturbedBlockInteriorUnmarked2D)
{
  checkPerturbedBlock<2>(0.02, out, success);
}
TEUCHOS_UNIT_TEST(FreeSurface, PerturbedBlockInteriorUnmarked3D)
{
  checkPerturbedBlock<3>(0.05, out, success);
}
TEUCHOS_UNIT_TEST(FreeSurface, FlatSurfaceMarked2D)
{
  checkFlatSurface<2>(0.02, out, success);
}
TEUCHOS_UNIT_TEST(FreeSurface, FlatSurfaceMarked3D)
{
  checkFlatSurface<3>(0.05, out, success);
}
TEUCHOS_UNIT_TEST(FreeSurface, ThinFilmMarked2D)
{
  checkThinFilm<2>(0.02, out, success);
}
TEUCHOS_UNIT_TEST(FreeSurface, ThinFilmMarked3D)
{
  checkThinFilm<3>(0.05, out, success);
}

}  // namespace
