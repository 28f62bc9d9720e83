#include "simulation/PeriodicScene.hpp"

#include <cmath>
#include <sstream>

#include "input/InputValidation.hpp"
#include "neighbors/DomainParameters.hpp"

namespace nami {

namespace {
const char* axisLetters = "XYZ";

// The stretch of axis a that the Block's lattice fills: round(extent / dx)
// spacings from its lower corner (LatticeBox).
struct Occupied {
  double lower, upper;
};

Occupied occupied(const Teuchos::ParameterList& scene, int a)
{
  const auto& block = scene.sublist("Block");
  const double lo = block.get<Teuchos::Array<double>>("Lower Corner")[a];
  const double hi = block.get<Teuchos::Array<double>>("Upper Corner")[a];
  const double dx = scene.get<double>("Particle Spacing");
  return {lo, lo + std::round((hi - lo) / dx) * dx};
}

// The lattice closes across the periodic face: it spans the period with a
// whole number of spacings.
template <int Dim>
bool closesAcross(const DomainSettings<Dim>& domain, const Teuchos::ParameterList& scene, int a)
{
  const Occupied o = occupied(scene, a);
  const double dx = scene.get<double>("Particle Spacing");
  return std::abs(o.lower - domain.lower[a]) <= 1e-6 * dx && std::abs(o.upper - domain.upper[a]) <= 1e-6 * dx;
}
}  // namespace

template <int Dim>
void requireSceneFitsPeriodicAxes(const DomainSettings<Dim>& domain, const Teuchos::ParameterList& scene,
                                  const std::string& periodicAxes)
{
  bool any = false;
  for (bool p : domain.periodic) any = any || p;
  if (!any) return;
  const std::string parameter = "parameter 'Nami/Domain/Periodic Axes' = '" + periodicAxes + "'";
  if (scene.get<std::string>("Type") != "Block")
    throw InputError(parameter + ": a '" + scene.get<std::string>("Type") +
                     "' scene cannot be periodic (its walls close every axis); accepted: Scene/Type = 'Block', or "
                     "Periodic Axes = 'None'");
  const double dx = scene.get<double>("Particle Spacing");
  for (int a = 0; a < Dim; ++a) {
    if (!domain.periodic[a] || closesAcross(domain, scene, a)) continue;
    const Occupied o = occupied(scene, a);
    const double gap = (domain.upper[a] - o.upper) + (o.lower - domain.lower[a]);
    const bool inside = o.lower >= domain.lower[a] - 1e-6 * dx && o.upper <= domain.upper[a] + 1e-6 * dx;
    if (inside && gap >= dx * (1.0 - 1e-6)) continue;  // a block with free surfaces a spacing or more apart
    std::ostringstream os;
    os << parameter << ": on the periodic axis " << axisLetters[a] << " the lattice of 'Nami/Scene/Block' fills "
       << o.lower << " to " << o.upper << " m (a whole number of 'Nami/Scene/Particle Spacing' " << dx
       << " m from its lower corner) in a domain of " << domain.lower[a] << " to " << domain.upper[a] << " m; ";
    if (!inside)
      os << "it must lie inside the domain, or its particles would overlap once wrapped";
    else
      os << "it leaves a gap of " << gap << " m across the face, less than one spacing: span the axis with a whole "
         << "number of spacings (the lattice then closes across the face), or leave at least one spacing";
    throw InputError(os.str());
  }
}

template <int Dim>
bool sceneFillsPeriodicBox(const DomainSettings<Dim>& domain, const Teuchos::ParameterList& scene)
{
  if (!allAxesPeriodic(domain) || scene.get<std::string>("Type") != "Block") return false;
  for (int a = 0; a < Dim; ++a)
    if (!closesAcross(domain, scene, a)) return false;
  return true;
}

template void requireSceneFitsPeriodicAxes<2>(const DomainSettings<2>&, const Teuchos::ParameterList&,
                                              const std::string&);
template void requireSceneFitsPeriodicAxes<3>(const DomainSettings<3>&, const Teuchos::ParameterList&,
                                              const std::string&);
template bool sceneFillsPeriodicBox<2>(const DomainSettings<2>&, const Teuchos::ParameterList&);
template bool sceneFillsPeriodicBox<3>(const DomainSettings<3>&, const Teuchos::ParameterList&);

}  // namespace nami
