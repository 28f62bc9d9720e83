#pragma once
// The "Scene" input sublist: what particles a run starts from.
#include <memory>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

void declareSceneParameters(Teuchos::ParameterList& valid, int dim);

/// Particle spacing of a validated "Scene" sublist.
double particleSpacing(const Teuchos::ParameterList& sceneList);
double referenceDensity(const Teuchos::ParameterList& sceneList);

/// The particles of a validated "Scene" sublist (its SceneLayout), each rank
/// holding a share; throws InputError as sceneLayout does.
/// The kernel sets the automatic number of wall layers and the particle mass,
/// rho0 dx^Dim / latticeSum, so that the summation density at rest is rho0.
/// IDs: the lattice first (perturbed if asked), then the Extra Fluid
/// Particles. Sets velocity (Drop, extra particles) and pressure (Initial
/// Pressure = Exact) where the scene defines them.
/// A Tank's obstacle is building 1 of the force probe, as a terrain's
/// buildings are numbered: its wall and dummy particles, those strictly
/// inside the box its particles fill (SceneLayout::obstacle) grown by this
/// many spacings; the tank's floor under it lies outside by half a spacing.
/// No field tags them (probes/BuildingForces.hpp, BuildingTags).
inline constexpr double obstacleTagMargin = 0.25;

template <int Dim>
std::unique_ptr<ParticleSet<Dim>> buildScene(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                             const Teuchos::ParameterList& sceneList, const Kernel<Dim>& kernel);

/// Throws InputError when an extra particle lies outside [lower, upper].
template <int Dim>
void requireExtraParticlesInside(const Teuchos::ParameterList& sceneList, const Point<Dim>& lower,
                                 const Point<Dim>& upper);

}  // namespace nami
