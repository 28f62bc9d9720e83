#pragma once
// The "Domain" and "Neighbors" input sublists: the box particles live in, and
// the neighbour-search skin. Corners have `dim` entries.
#include <Teuchos_ParameterList.hpp>

#include "neighbors/ParticleDomain.hpp"

namespace nami {

void declareDomainParameters(Teuchos::ParameterList& valid, int dim);

/// Settings from a validated input root (its "Domain", "Neighbors" and
/// "Partition" sublists) for a kernel of the given support.
template <int Dim>
DomainSettings<Dim> domainSettingsFromParameters(const Teuchos::ParameterList& root, double support);

}  // namespace nami
