#include "neighbors/DomainParameters.hpp"

#include <cmath>
#include <sstream>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"

namespace nami {

namespace {
const char* axisLetters = "XYZ";
}  // namespace

std::vector<std::string> periodicAxesNames(int dim)
{
  std::vector<std::string> names{"None"};
  // Every non-empty subset of the axes, letters in axis order: X, Y, XY, Z, XZ, YZ, XYZ.
  for (int mask = 1; mask < (1 << dim); ++mask) {
    std::string name;
    for (int a = 0; a < dim; ++a)
      if (mask & (1 << a)) name += axisLetters[a];
    names.push_back(name);
  }
  return names;
}

void declareDomainParameters(Teuchos::ParameterList& valid, int dim)
{
  auto& domain = addSublist(valid, "Domain",
                            "The box that holds every particle; one that leaves it through a face "
                            "that is not periodic is removed and counted in the run log");
  addPoint(domain, "Lower Corner", Teuchos::Array<double>(dim, -0.1), dim, "Lower corner of the box (m)");
  addPoint(domain, "Upper Corner", Teuchos::Array<double>(dim, 1.1), dim, "Upper corner of the box (m)");
  addEnum(domain, "Periodic Axes", "None", periodicAxesNames(dim),
          "Axes whose two faces are joined, with period Upper - Lower Corner on that axis: a particle leaving "
          "through one face comes back through the other, and pairs interact across them (nearest image). Each "
          "periodic axis must be at least 3 search radii long, 3 x support x (1 + Neighbors/Skin); a Tank scene "
          "cannot have one (its walls close every axis)");
  auto& neighbors = addSublist(valid, "Neighbors", "Neighbour search");
  addNumber(neighbors, "Skin", 0.1, 0.0, 2.0,
            "Extra search distance, as a fraction of the kernel support: lists are rebuilt only when a particle "
            "moved more than half of it (0 rebuilds every step)");
  addEnum(neighbors, "Storage", "Automatic", {"Automatic", "Compact", "Indices"},
          "How the neighbour lists are held between rebuilds; every choice gives the same results to the bit. "
          "Compact: one bit per candidate of the cell stencil, about 90 bytes per particle in 3D; Indices: 4 bytes "
          "per neighbour (about 570 bytes per particle in 3D, 150 in 2D), pair passes up to 1.5 times as fast "
          "and a 3D step 8-28 % shorter (doc/performance.md); Automatic: Compact in 3D, Indices in 2D");
  addEnum(neighbors, "Pair Geometry", "Automatic", {"Automatic", "Stored", "Recomputed"},
          "Whether a projection step forms each pair's distance and kernel gradient once, after its ghost "
          "refresh, and its pair passes read them (Stored: about 40 bytes per pair in 2D, 48 in 3D), or every "
          "pass forms them again (Recomputed); the same results to the bit. Automatic: Stored in 2D, Recomputed "
          "in 3D, where the pairs would hold more than the rest of the run");
}

NeighborStorage neighborStorageFromName(const std::string& name, int dim)
{
  return name == "Indices" || (name == "Automatic" && dim == 2) ? NeighborStorage::Indices : NeighborStorage::Compact;
}

template <int Dim>
DomainSettings<Dim> domainSettingsFromParameters(const Teuchos::ParameterList& root, double support)
{
  const auto& domain = root.sublist("Domain");
  const auto lower = domain.get<Teuchos::Array<double>>("Lower Corner");
  const auto upper = domain.get<Teuchos::Array<double>>("Upper Corner");
  const auto periodic = domain.get<std::string>("Periodic Axes");
  DomainSettings<Dim> s;
  for (int a = 0; a < Dim; ++a) {
    s.lower[a] = lower[a];
    s.upper[a] = upper[a];
    s.periodic[a] = periodic.find(axisLetters[a]) != std::string::npos;
  }
  s.support = support;
  s.skin = root.sublist("Neighbors").get<double>("Skin") * support;
  const auto storage = root.sublist("Neighbors").get<std::string>("Storage");
  s.neighborStorage = storage == "Indices" || (storage == "Automatic" && Dim == 2) ? NeighborStorage::Indices
                                                                                   : NeighborStorage::Compact;
  s.method = partitionMethodFromName(root.sublist("Partition").get<std::string>("Method"));
  s.imbalanceThreshold = root.sublist("Partition").get<double>("Imbalance Threshold");
  s.boundaryWeight = root.sublist("Partition").get<double>("Boundary Weight");
  return s;
}

template <int Dim>
void requirePeriodicAxesFit(const DomainSettings<Dim>& s, const std::string& periodicAxes)
{
  const double radius = s.support + s.skin;
  for (int a = 0; a < Dim; ++a) {
    if (!s.periodic[a]) continue;
    const double length = s.upper[a] - s.lower[a];
    // The same test as CellGrid's: at least three whole cells of the search radius.
    if (std::floor(length / radius) >= 3.0) continue;
    std::ostringstream os;
    os << "parameter 'Nami/Domain/Periodic Axes' = '" << periodicAxes << "': the domain is " << length
       << " m long on axis " << axisLetters[a] << ", shorter than the 3 search radii a periodic axis needs (3 x "
       << "support x (1 + Neighbors/Skin) = " << 3.0 * radius << " m); lengthen the domain on that axis, refine "
       << "Scene/Particle Spacing or make the axis non-periodic";
    throw InputError(os.str());
  }
}

template <int Dim>
bool allAxesPeriodic(const DomainSettings<Dim>& s)
{
  for (bool p : s.periodic)
    if (!p) return false;
  return true;
}

template DomainSettings<2> domainSettingsFromParameters<2>(const Teuchos::ParameterList&, double);
template DomainSettings<3> domainSettingsFromParameters<3>(const Teuchos::ParameterList&, double);
template void requirePeriodicAxesFit<2>(const DomainSettings<2>&, const std::string&);
template void requirePeriodicAxesFit<3>(const DomainSettings<3>&, const std::string&);
template bool allAxesPeriodic<2>(const DomainSettings<2>&);
template bool allAxesPeriodic<3>(const DomainSettings<3>&);

}  // namespace nami
