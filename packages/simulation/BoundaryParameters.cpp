#include "simulation/BoundaryParameters.hpp"

#include <string>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "input/ValueText.hpp"

namespace nami {

void declareBoundaryParameters(Teuchos::ParameterList& valid, int dim)
{
  auto& boundaries = addSublist(valid, "Boundaries", "Open-boundary operators: sponge zone and outflow plane");
  auto& sponge = addSublist(boundaries, "Sponge",
                            "A damping zone: after each step fluid velocities are relaxed, u <- u / (1 + dt "
                            "alpha(s)), alpha rising as Strength s^2 from Start (s = 0) to End (s = 1) and staying "
                            "at Strength beyond (Altomare et al. 2017; doc/theory.md)");
  addBool(sponge, "Enabled", false, "Whether the run has the sponge");
  addInteger(sponge, "Axis", 0, 0, dim - 1, "The axis along which the zone runs");
  addNumber(sponge, "Start", 0.0, -1e9, 1e9, "Coordinate where the damping begins (alpha = 0) (m)");
  addNumber(sponge, "End", 1.0, -1e9, 1e9,
            "Coordinate where the damping reaches Strength (m); below Start, the zone runs towards -Axis");
  addNumber(sponge, "Strength", 10.0, 0.0, 1e9, "alpha_max, the relaxation rate at and beyond End (1/s)");
  auto& outflow = addSublist(boundaries, "Outflow",
                             "A plane beyond which fluid particles are deleted (at the next neighbour-list rebuild, "
                             "which a crossing triggers) and counted in the run log and summary");
  addBool(outflow, "Enabled", false, "Whether the run has the outflow plane");
  addInteger(outflow, "Axis", 0, 0, dim - 1, "The axis normal to the plane");
  addNumber(outflow, "Position", 1.0, -1e9, 1e9, "The plane's coordinate on Axis (m)");
  addInteger(outflow, "Side", 1, -1, 1,
             "+1: fluid particles with a coordinate above Position are deleted; -1: those below");
}

std::optional<SpongeZone> spongeFromParameters(const Teuchos::ParameterList& input)
{
  const auto& list = input.sublist("Boundaries").sublist("Sponge");
  if (!list.get<bool>("Enabled")) return std::nullopt;
  const std::string path = "Nami/Boundaries/Sponge";
  SpongeZone zone;
  zone.axis = list.get<int>("Axis");
  zone.start = list.get<double>("Start");
  zone.end = list.get<double>("End");
  zone.strength = list.get<double>("Strength");
  if (zone.end == zone.start)
    throw InputError("parameters '" + path + "/Start' and 'End' are both " + numberText(zone.start) +
                     "; accepted: End != Start (the zone runs from Start to End)");
  return zone;
}

template <int Dim>
std::optional<OutflowPlane> outflowFromParameters(const Teuchos::ParameterList& input,
                                                  const DomainSettings<Dim>& domain)
{
  const auto& list = input.sublist("Boundaries").sublist("Outflow");
  if (!list.get<bool>("Enabled")) return std::nullopt;
  const std::string path = "Nami/Boundaries/Outflow";
  OutflowPlane plane;
  plane.axis = list.get<int>("Axis");
  plane.position = list.get<double>("Position");
  plane.side = list.get<int>("Side");
  if (plane.side == 0) throw InputError("parameter '" + path + "/Side' = 0 is not accepted; accepted: 1, -1");
  const double lower = domain.lower[plane.axis], upper = domain.upper[plane.axis];
  if (!(plane.position > lower && plane.position < upper))
    throw InputError("parameter '" + path + "/Position' = " + numberText(plane.position) +
                     " lies outside the domain box on that axis ('Nami/Domain': " + numberText(lower) + " to " +
                     numberText(upper) + "); accepted: a position inside it");
  return plane;
}

template std::optional<OutflowPlane> outflowFromParameters<2>(const Teuchos::ParameterList&, const DomainSettings<2>&);
template std::optional<OutflowPlane> outflowFromParameters<3>(const Teuchos::ParameterList&, const DomainSettings<3>&);

}  // namespace nami
