#pragma once
// Where a deck puts its probes, checked against the domain and the scene's
// solids before anything is built: a pressure sensor or a water-level gauge
// outside the Domain, or inside a wall or the obstacle, would only ever
// record zeros. A sensor sits on a wall's face and reads the fluid Offset
// spacings along its normal; both points must lie in the Domain and at most
// half a Particle Spacing into a solid. A gauge's vertical line must stand
// in the Domain, inside a tank's inner footprint, and not wholly inside the
// obstacle.
#include <Teuchos_ParameterList.hpp>

#include "neighbors/ParticleDomain.hpp"
#include "scene/SceneLayout.hpp"

namespace nami {

/// Throws InputError naming the parameter, the index and name of the first
/// misplaced probe, the point, and what it lies in.
template <int Dim>
void requireProbesPlaced(const Teuchos::ParameterList& probesList, const SceneLayout<Dim>& scene,
                         const DomainSettings<Dim>& domain);

}  // namespace nami
