#pragma once
// The "Domain" and "Neighbors" input sublists: the box particles live in, its
// periodic axes, and the neighbour-search skin. Corners have `dim` entries.
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "neighbors/ParticleDomain.hpp"

namespace nami {

void declareDomainParameters(Teuchos::ParameterList& valid, int dim);

/// Accepted values of "Domain/Periodic Axes" in `dim` dimensions: None, X, Y,
/// XY (and Z, XZ, YZ, XYZ in 3D).
std::vector<std::string> periodicAxesNames(int dim);

/// The storage that "Neighbors/Storage" names in `dim` dimensions
/// (Automatic: Compact in 3D, Indices in 2D).
NeighborStorage neighborStorageFromName(const std::string& name, int dim);

/// Settings from a validated input root (its "Domain", "Neighbors" and
/// "Partition" sublists) for a kernel of the given support.
template <int Dim>
DomainSettings<Dim> domainSettingsFromParameters(const Teuchos::ParameterList& root, double support);

/// Throws InputError, naming 'Nami/Domain/Periodic Axes', when a periodic axis
/// is shorter than three search radii (3 (support + skin)): the cell grid
/// needs three cells on it for the nearest image to be the true neighbour.
/// Call once the corners are known to be ordered.
template <int Dim>
void requirePeriodicAxesFit(const DomainSettings<Dim>& settings, const std::string& periodicAxes);

/// True when every axis of the domain is periodic.
template <int Dim>
bool allAxesPeriodic(const DomainSettings<Dim>& settings);

}  // namespace nami
