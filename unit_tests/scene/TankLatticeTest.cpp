// A Tank scene is one lattice: with a tank, a water column and an obstacle
// whose extents are not whole numbers of spacings, every particle sits on a
// site lower + (k + 1/2) dx of the tank's lattice (to rounding), no two share
// a site, the fluid lies inside the tank's inner box as placed on the lattice
// (its corners moved to the nearest plane lower + n dx), and every site of the
// walls around that box, `layers` deep and up to the rim, holds a wall or
// dummy particle: the walls are closed at every edge and corner. (Boxes
// rounded each on its own lattice left a seam at the corners, through which
// fluid leaked.) The obstacle's particles, and only they, are building 1
// (BuildingTags::box of its box), which the force probe measures; no field
// on every particle holds it. Built at 1, 2 and 3 ranks.
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <utility>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "SceneTestSupport.hpp"
#include "probes/BuildingForces.hpp"
#include "scene/SceneLayout.hpp"
#include "scene/SceneParameters.hpp"

namespace {
using namespace nami;
using testing::numbers;

constexpr double dx = 0.05;

template <int Dim>
Teuchos::Array<double> corner(double x, double y, double z)
{
  return Dim == 2 ? numbers({x, z}) : numbers({x, y, z});
}

template <int Dim>
void checkTankIsOneLattice(Teuchos::FancyOStream& out, bool& success)
{
  Teuchos::ParameterList scene("Scene");
  scene.set("Particle Spacing", dx);
  scene.sublist("Tank").set("Inner Upper Corner", corner<Dim>(0.53, 0.37, 0.3));  // 10.6 x 7.4 x 6 spacings
  scene.sublist("Water Column").set("Lower Corner", corner<Dim>(0.31, 0.0, 0.0));
  scene.sublist("Water Column").set("Upper Corner", corner<Dim>(0.53, 0.37, 0.21));
  auto& obstacle = scene.sublist("Obstacle");
  obstacle.set("Enabled", true);
  obstacle.set("Lower Corner", corner<Dim>(0.06, 0.11, 0.0));
  obstacle.set("Upper Corner", corner<Dim>(0.17, 0.26, 0.13));
  const auto particles = testing::buildTestScene<Dim>(Teuchos::DefaultComm<int>::getComm(), scene);
  const auto all = testing::gatherScene(*particles);
  constexpr int up = Dim - 1;
  const double given[3] = {0.53, 0.37, 0.3};
  int n[Dim];  // the inner box in whole spacings, as placed on the lattice
  for (int a = 0; a < Dim; ++a) n[a] = static_cast<int>(std::lround(given[a == up ? 2 : a] / dx));
  const int layers = 3;  // ceil(support / dx), support 2h = 3 dx

  std::map<std::array<int, Dim>, double> sites;  // site -> kind
  double offLattice = 0.0;
  int shared = 0, fluidOutside = 0;
  for (const auto& row : all.rows) {
    std::array<int, Dim> k;
    for (int a = 0; a < Dim; ++a) {
      const double s = row.x[a] / dx - 0.5;
      k[a] = static_cast<int>(std::lround(s));
      offLattice = std::max(offLattice, std::abs(s - k[a]));
    }
    shared += !sites.emplace(k, row.kind).second;
    if (row.kind == static_cast<double>(ParticleKind::Fluid))
      for (int a = 0; a < Dim; ++a) fluidOutside += k[a] < 0 || k[a] >= n[a];
  }
  // Every site of the walls: outside the inner box, within `layers` of it, below the rim.
  int wallSites = 0, missing = 0;
  std::array<int, Dim> k;
  std::function<void(int)> visit = [&](int a) {
    if (a == Dim) {
      bool inside = true;
      for (int b = 0; b < Dim; ++b) inside = inside && k[b] >= 0 && k[b] < n[b];
      if (inside) return;
      ++wallSites;
      const auto it = sites.find(k);
      missing += it == sites.end() || it->second == static_cast<double>(ParticleKind::Fluid);
      return;
    }
    const int last = a == up ? n[a] - 1 : n[a] + layers - 1;
    for (k[a] = -layers; k[a] <= last; ++k[a]) visit(a + 1);
  };
  visit(0);
  out << Dim << "D: " << all.rows.size() << " particles, largest distance from a lattice site " << offLattice
      << " dx, shared sites " << shared << ", fluid outside the inner box " << fluidOutside << ", wall sites "
      << wallSites << " of which empty " << missing << "\n";
  TEST_COMPARE(offLattice, <=, 1e-9);
  TEST_EQUALITY(shared, 0);
  TEST_EQUALITY(fluidOutside, 0);
  TEST_COMPARE(wallSites, >, 0);
  TEST_EQUALITY(missing, 0);

  // The obstacle on the lattice: sites 1-2 along x (0.06 and 0.17 go to the
  // planes 0.05 and 0.15), 2-4 along y, 0-2 up: 18 particles in 3D, 6 in 2D.
  const int from[3] = {1, 2, 0}, to[3] = {2, 4, 2};
  // Tagged by the obstacle's box, as the force probe tags them: no field on every particle.
  TEST_ASSERT(!particles->hasField(fields::building));
  const Teuchos::ParameterList complete = testing::validatedScene(scene, Dim);
  const Kernel<Dim> kernel(KernelType::WendlandC2, 1.5 * dx);
  const SceneLayout<Dim> layout = sceneLayout<Dim>(*particles->comm(), complete, kernel);
  TEST_ASSERT(layout.obstacle.has_value());
  if (!layout.obstacle) return;
  const BuildingTags<Dim> tags =
      BuildingTags<Dim>::box(layout.obstacle->lower, layout.obstacle->upper, obstacleTagMargin * dx);
  const auto tag = tags.on(*particles);
  const ConstFieldView x = std::as_const(*particles).field(fields::position);
  const ConstFieldView kind = std::as_const(*particles).field(fields::kind);
  long long counts[2] = {0, 0}, totals[2] = {0, 0};  // tagged, tagged wrongly or missed
  for (int i = 0; i < particles->numOwned(); ++i) {
    bool inObstacle = kind(i) != static_cast<double>(ParticleKind::Fluid);
    for (int a = 0; a < Dim; ++a) {
      const int site = static_cast<int>(std::lround(x(i, a) / dx - 0.5)), axis = a == up ? 2 : a;
      inObstacle = inObstacle && site >= from[axis] && site <= to[axis];
    }
    counts[0] += tag(i) == 1;
    counts[1] += (tag(i) == 1) != inObstacle || (tag(i) != 0 && tag(i) != 1);
  }
  Teuchos::reduceAll(*particles->comm(), Teuchos::REDUCE_SUM, 2, counts, totals);
  out << "obstacle particles tagged as building 1: " << totals[0] << ", wrongly tagged or missed " << totals[1] << "\n";
  TEST_EQUALITY(totals[0], Dim == 3 ? 18 : 6);
  TEST_EQUALITY(totals[1], 0);
}

TEUCHOS_UNIT_TEST(TankLattice, OneLatticeAndClosedWalls2D)
{
  checkTankIsOneLattice<2>(out, success);
}
TEUCHOS_UNIT_TEST(TankLattice, OneLatticeAndClosedWalls3D)
{
  checkTankIsOneLattice<3>(out, success);
}

}  // namespace
