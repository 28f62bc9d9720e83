// The layout of a scene, known before any particle exists, is the scene the
// builder makes: its counts by kind are those of the built particles (the
// memory estimate relies on them), and its solids contain the wall and dummy
// particles and no fluid one.
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "SceneTestSupport.hpp"
#include "scene/SceneLayout.hpp"

namespace {
using namespace nami;
using testing::numbers;

template <int Dim>
Teuchos::ParameterList tankWithObstacle()
{
  Teuchos::ParameterList scene("Scene");
  scene.set("Particle Spacing", 0.05);
  scene.sublist("Tank").set("Inner Upper Corner", numbers(Dim == 2 ? std::initializer_list<double>{1.6, 1.0}
                                                                   : std::initializer_list<double>{1.6, 0.6, 1.0}));
  scene.sublist("Water Column")
      .set("Upper Corner",
           numbers(Dim == 2 ? std::initializer_list<double>{0.5, 0.5} : std::initializer_list<double>{0.5, 0.6, 0.5}));
  auto& obstacle = scene.sublist("Obstacle");
  obstacle.set("Enabled", true);
  obstacle.set("Lower Corner", numbers(Dim == 2 ? std::initializer_list<double>{0.9, 0.0}
                                                : std::initializer_list<double>{0.9, 0.2, 0.0}));
  // 0.23 is not a whole number of spacings: the particles fill 0.25.
  obstacle.set("Upper Corner", numbers(Dim == 2 ? std::initializer_list<double>{1.13, 0.3}
                                                : std::initializer_list<double>{1.13, 0.4, 0.3}));
  scene.sublist("Extra Fluid Particles")
      .set("Positions",
           numbers(Dim == 2 ? std::initializer_list<double>{0.3, 0.8} : std::initializer_list<double>{0.3, 0.3, 0.8}));
  return scene;
}

template <int Dim>
void checkLayoutIsTheScene(const Teuchos::ParameterList& given, GlobalId extras, Teuchos::FancyOStream& out,
                           bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const Teuchos::ParameterList scene = testing::validatedScene(given, Dim);
  const double dx = particleSpacing(scene);
  const Kernel<Dim> kernel(KernelType::WendlandC2, 1.5 * dx);
  const SceneLayout<Dim> layout = sceneLayout<Dim>(*comm, scene, kernel);
  const auto all = testing::gatherScene(*buildScene<Dim>(comm, scene, kernel));

  ParticleCounts built;
  int fluidInSolid = 0, boundaryOutside = 0;
  for (const auto& row : all.rows) {
    const auto kind = static_cast<ParticleKind>(static_cast<int>(row.kind));
    const bool inSolid = !layout.solidContaining(row.x, 0.25 * dx).empty();
    if (kind == ParticleKind::Fluid) {
      ++built.fluid;
      fluidInSolid += inSolid;
    } else {
      (kind == ParticleKind::Wall ? built.wall : built.dummy) += 1;
      boundaryOutside += !inSolid;
    }
  }
  const ParticleCounts counted = layout.counts();
  out << "layout: " << counted.fluid << " fluid, " << counted.wall << " wall, " << counted.dummy << " dummy\n";
  TEST_EQUALITY(counted.fluid, built.fluid);
  TEST_EQUALITY(counted.wall, built.wall);
  TEST_EQUALITY(counted.dummy, built.dummy);
  TEST_EQUALITY(counted.total(), static_cast<GlobalId>(all.rows.size()));
  TEST_EQUALITY(layout.latticeEnd, counted.total() - extras);  // the extra particles hold the last IDs
  TEST_EQUALITY_CONST(fluidInSolid, 0);
  TEST_EQUALITY_CONST(boundaryOutside, 0);
}
}  // namespace

TEUCHOS_UNIT_TEST(SceneLayout, TankWithObstacleIsTheBuiltScene2D)
{
  checkLayoutIsTheScene<2>(tankWithObstacle<2>(), 1, out, success);
}

TEUCHOS_UNIT_TEST(SceneLayout, TankWithObstacleIsTheBuiltScene3D)
{
  checkLayoutIsTheScene<3>(tankWithObstacle<3>(), 1, out, success);
}

TEUCHOS_UNIT_TEST(SceneLayout, DropIsTheBuiltScene)
{
  Teuchos::ParameterList scene("Scene");
  scene.set("Type", "Drop");
  scene.set("Particle Spacing", 0.05);
  checkLayoutIsTheScene<2>(scene, 0, out, success);
}

TEUCHOS_UNIT_TEST(SceneLayout, SolidsOfTheTank)
{
  const Teuchos::ParameterList scene = testing::validatedScene(tankWithObstacle<2>(), 2);
  const SceneLayout<2> layout =
      sceneLayout<2>(*Teuchos::DefaultComm<int>::getComm(), scene, Kernel<2>(KernelType::WendlandC2, 0.075));
  const double margin = 0.025;
  // On the faces (the sensors' place) and in the fluid: no solid.
  for (const Point<2>& p : {Point<2>{1.6, 0.1}, Point<2>{0.0, 0.5}, Point<2>{0.5, 0.0}, Point<2>{0.9, 0.1},
                            Point<2>{1.15, 0.1}, Point<2>{0.5, 0.5}, Point<2>{1.7, 1.2}})
    TEST_ASSERT(layout.solidContaining(p, margin).empty());
  // In the walls, the floor and the obstacle, whose particles fill up to x = 1.15.
  for (const Point<2>& p : {Point<2>{1.65, 0.1}, Point<2>{-0.05, 0.5}, Point<2>{0.5, -0.1}})
    TEST_ASSERT(layout.solidContaining(p, margin).find("'Nami/Scene/Tank'") != std::string::npos);
  for (const Point<2>& p : {Point<2>{1.0, 0.1}, Point<2>{1.12, 0.25}})
    TEST_ASSERT(layout.solidContaining(p, margin).find("'Nami/Scene/Obstacle'") != std::string::npos);
}

TEUCHOS_UNIT_TEST(SceneLayout, ColumnOverlappingTheObstacleIsRefused)
{
  Teuchos::ParameterList scene = tankWithObstacle<2>();
  scene.sublist("Water Column").set("Upper Corner", numbers({1.0, 0.5}));
  const std::string message = testing::inputErrorOf(scene);
  out << message << "\n";
  TEST_ASSERT(message.find("'Nami/Scene/Water Column'") != std::string::npos);
  TEST_ASSERT(message.find("overlaps 'Nami/Scene/Obstacle'") != std::string::npos);
  // Touching it is fine.
  scene.sublist("Water Column").set("Upper Corner", numbers({0.9, 0.5}));
  TEST_EQUALITY(testing::inputErrorOf(scene), "");
}
