#pragma once
// The "Scene" input sublist: what particles a run starts from.
#include <memory>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include "core/ParticleSet.hpp"

namespace nami {

void declareSceneParameters(Teuchos::ParameterList& valid, int dim);

/// Particle spacing of a validated "Scene" sublist.
double particleSpacing(const Teuchos::ParameterList& sceneList);
double referenceDensity(const Teuchos::ParameterList& sceneList);

/// The particles of a validated "Scene" sublist, each rank holding a share.
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> buildScene(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                             const Teuchos::ParameterList& sceneList);

}  // namespace nami
