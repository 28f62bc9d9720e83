#pragma once
// The "Boundaries" input sublist: the open-boundary operators a scene
// switches on, the sponge zone (operators/SpongeLayer.hpp) and the outflow
// plane (neighbors/OutflowPlane.hpp). Absent from a run that does not enable them.
#include <optional>

#include <Teuchos_ParameterList.hpp>

#include "neighbors/OutflowPlane.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "operators/SpongeLayer.hpp"

namespace nami {

void declareBoundaryParameters(Teuchos::ParameterList& valid, int dim);

/// The sponge of a validated input, or none; throws InputError naming the
/// parameter for Start = End.
std::optional<SpongeZone> spongeFromParameters(const Teuchos::ParameterList& input);

/// The outflow plane of a validated input, or none; throws InputError naming
/// the parameter for Side 0 or a position outside the domain box on its axis.
template <int Dim>
std::optional<OutflowPlane> outflowFromParameters(const Teuchos::ParameterList& input,
                                                  const DomainSettings<Dim>& domain);

}  // namespace nami
