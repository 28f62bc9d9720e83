#include "scene/SceneParameters.hpp"

#include <utility>

#include "input/ParameterSpec.hpp"
#include "scene/Drop.hpp"
#include "scene/ExtraParticles.hpp"
#include "scene/InitialFlow.hpp"
#include "scene/LatticePerturbation.hpp"
#include "scene/ParticleBuilder.hpp"
#include "scene/SceneLayout.hpp"
#include "scene/SolitaryWave.hpp"
#include "scene/TerrainParameters.hpp"

namespace nami {

void declareSceneParameters(Teuchos::ParameterList& valid, int dim)
{
  auto& scene = addSublist(valid, "Scene", "The particles a run starts from");
  addEnum(scene, "Type", "Tank", {"Block", "Tank", "Drop", "Terrain"},
          "Block: one block of fluid particles on a lattice; Tank: a water column in an open-topped tank of wall "
          "particles, with an optional box obstacle; Drop: a circle or sphere of fluid with a straining velocity "
          "field, no walls; Terrain: still water over a bed from an elevation raster or a 2D profile (Terrain)");
  addNumber(scene, "Particle Spacing", 0.025, 1e-9, 1e9, "Lattice spacing dx (m): the resolution of the run");
  addNumber(scene, "Reference Density", 1000.0, 1e-9, 1e9, "Rest density rho0 of the fluid (kg/m^3)");
  addEnum(scene, "Initial Pressure", "Hydrostatic", {"Hydrostatic", "Zero", "Exact", "Taylor-Green"},
          "Fluid pressure at t = 0: rho0 |g| (depth below the highest lattice fluid particle, or below the "
          "solitary wave's surface where there is one), 0, the scene's "
          "exact solution (Type = Drop only: rho0 A0^2 (R^2 - r^2) / Dimension), or the Taylor-Green vortex's "
          "(see Initial Velocity)");
  declareInitialFlowParameters(scene, dim);
  auto& block = addSublist(scene, "Block", "A block of fluid particles (Type = Block)");
  addPoint(block, "Lower Corner", Teuchos::Array<double>(dim, 0.0), dim, "Lower corner of the block (m)");
  addPoint(block, "Upper Corner", Teuchos::Array<double>(dim, 1.0), dim, "Upper corner of the block (m)");

  auto& tank = addSublist(scene, "Tank", "An open-topped tank (Type = Tank); the last axis points up");
  addPoint(tank, "Inner Lower Corner", Teuchos::Array<double>(dim, 0.0), dim, "Inner corner at the floor (m)");
  addPoint(tank, "Inner Upper Corner", Teuchos::Array<double>(dim, 1.0), dim,
           "Opposite inner corner; its last coordinate is the rim height (m)");
  addInteger(tank, "Wall Layers", 0, 0, 20,
             "Layers of wall and dummy particles; 0 = as many as fill the kernel support");
  auto& column = addSublist(scene, "Water Column", "The fluid a Tank starts with");
  addPoint(column, "Lower Corner", Teuchos::Array<double>(dim, 0.0), dim, "Lower corner of the water column (m)");
  Teuchos::Array<double> columnTop(dim, 0.5);
  addPoint(column, "Upper Corner", columnTop, dim, "Upper corner of the water column (m)");
  auto& obstacle = addSublist(scene, "Obstacle", "A solid box standing in the tank");
  addBool(obstacle, "Enabled", false, "Whether the tank holds the obstacle");
  addPoint(obstacle, "Lower Corner", Teuchos::Array<double>(dim, 0.4), dim, "Lower corner of the box (m)");
  addPoint(obstacle, "Upper Corner", Teuchos::Array<double>(dim, 0.6), dim, "Upper corner of the box (m)");
  declareSolitaryWaveParameters(scene);
  declareDropParameters(scene, dim);
  declareTerrainParameters(scene, dim);
  declarePerturbationParameters(scene);
  declareExtraParticleParameters(scene, dim);
}

double particleSpacing(const Teuchos::ParameterList& sceneList)
{
  return sceneList.get<double>("Particle Spacing");
}

double referenceDensity(const Teuchos::ParameterList& sceneList)
{
  return sceneList.get<double>("Reference Density");
}

template <int Dim>
std::unique_ptr<ParticleSet<Dim>> buildScene(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                             const Teuchos::ParameterList& sceneList, const Kernel<Dim>& kernel)
{
  const SceneLayout<Dim> layout = sceneLayout<Dim>(*comm, sceneList, kernel);
  const double dx = layout.spacing;
  const double rho0 = referenceDensity(sceneList);
  const double density = rho0 / latticeSum(kernel, dx);
  auto particles = layout.terrain ? buildParticles<Dim>(comm, *layout.terrain, layout.boxes, density)
                                  : buildParticles<Dim>(comm, layout.boxes, density);
  const auto& perturbation = sceneList.sublist("Perturbation");
  perturbLattice<Dim>(*particles, perturbation.get<double>("Amplitude") * dx,
                      static_cast<std::uint64_t>(perturbation.get<int>("Seed")), 0, layout.latticeEnd);
  if (sceneList.get<std::string>("Type") == "Drop")
    setDropInitialState<Dim>(*particles, layout.drop, rho0, sceneList.get<std::string>("Initial Pressure") == "Exact",
                             0, layout.latticeEnd);
  setExtraParticleState<Dim>(*particles, layout.extras, layout.latticeEnd);
  return particles;
}

template <int Dim>
void requireExtraParticlesInside(const Teuchos::ParameterList& sceneList, const Point<Dim>& lower,
                                 const Point<Dim>& upper)
{
  requireInsideBox<Dim>(extraParticlesFromParameters<Dim>(sceneList.sublist("Extra Fluid Particles")), lower, upper);
}

template std::unique_ptr<ParticleSet<2>> buildScene<2>(const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                       const Teuchos::ParameterList&, const Kernel<2>&);
template std::unique_ptr<ParticleSet<3>> buildScene<3>(const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                       const Teuchos::ParameterList&, const Kernel<3>&);
template void requireExtraParticlesInside<2>(const Teuchos::ParameterList&, const Point<2>&, const Point<2>&);
template void requireExtraParticlesInside<3>(const Teuchos::ParameterList&, const Point<3>&, const Point<3>&);

}  // namespace nami
