#pragma once
// The "Boundaries" input sublist: the boundary operators a scene switches
// on, the sponge zone (operators/SpongeLayer.hpp), the outflow plane
// (neighbors/OutflowPlane.hpp), a moving wall (boundaries/MovingWall.hpp) and
// the open boundaries Inflow and Open Outlet (boundaries/OpenBoundary.hpp).
// Absent from a run that does not enable them.
#include <optional>

#include <Teuchos_ParameterList.hpp>

#include <vector>

#include "boundaries/MovingWall.hpp"
#include "boundaries/OpenBoundary.hpp"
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

/// The moving wall of a validated input, or none; reads its table file.
/// Throws InputError naming the parameter for an empty box, a zero
/// direction, or a missing or malformed table file.
template <int Dim>
std::optional<MovingWallSettings<Dim>> movingWallFromParameters(const Teuchos::ParameterList& input);

/// The enabled open boundaries of a validated input (Inflow, then Open
/// Outlet), their series files read. Throws InputError naming the parameter
/// for a plane or buffer outside the domain, a buffer thinner than the
/// kernel support, a level not above the bed, a missing or malformed series
/// file, or zero gravity.
template <int Dim>
std::vector<OpenBoundarySettings<Dim>> openBoundariesFromParameters(const Teuchos::ParameterList& input,
                                                                    const DomainSettings<Dim>& domain, double spacing,
                                                                    double support, double referenceDensity);

}  // namespace nami
