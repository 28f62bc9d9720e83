#include "scene/SceneParameters.hpp"

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "scene/ParticleBuilder.hpp"

namespace nami {

void declareSceneParameters(Teuchos::ParameterList& valid, int dim)
{
  auto& scene = addSublist(valid, "Scene", "The particles a run starts from");
  addEnum(scene, "Type", "Block", {"Block"}, "Block: one block of fluid particles on a lattice");
  addNumber(scene, "Particle Spacing", 0.025, 1e-9, 1e9, "Lattice spacing dx (m): the resolution of the run");
  addNumber(scene, "Reference Density", 1000.0, 1e-9, 1e9, "Rest density rho0 of the fluid (kg/m^3)");
  auto& block = addSublist(scene, "Block", "A block of fluid particles (Type = Block)");
  addPoint(block, "Lower Corner", Teuchos::Array<double>(dim, 0.0), dim, "Lower corner of the block (m)");
  addPoint(block, "Upper Corner", Teuchos::Array<double>(dim, 1.0), dim, "Upper corner of the block (m)");
}

double particleSpacing(const Teuchos::ParameterList& sceneList) { return sceneList.get<double>("Particle Spacing"); }

double referenceDensity(const Teuchos::ParameterList& sceneList)
{
  return sceneList.get<double>("Reference Density");
}

template <int Dim>
std::unique_ptr<ParticleSet<Dim>> buildScene(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                             const Teuchos::ParameterList& sceneList)
{
  const auto& block = sceneList.sublist("Block");
  const auto lo = block.get<Teuchos::Array<double>>("Lower Corner");
  const auto hi = block.get<Teuchos::Array<double>>("Upper Corner");
  const double dx = particleSpacing(sceneList);
  Point<Dim> lower, upper;
  for (int a = 0; a < Dim; ++a) {
    lower[a] = lo[a];
    upper[a] = hi[a];
    if (!(hi[a] - lo[a] >= dx))
      throw InputError("Nami/Scene/Block: the block must be at least one Particle Spacing (" + std::to_string(dx) +
                       ") wide on axis " + std::to_string(a) + "; got corners " + std::to_string(lo[a]) + " and " +
                       std::to_string(hi[a]));
  }
  return buildParticles<Dim>(comm, {LatticeBox<Dim>(lower, upper, dx, ParticleKind::Fluid)},
                             referenceDensity(sceneList));
}

template std::unique_ptr<ParticleSet<2>> buildScene<2>(const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                       const Teuchos::ParameterList&);
template std::unique_ptr<ParticleSet<3>> buildScene<3>(const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                       const Teuchos::ParameterList&);

}  // namespace nami
