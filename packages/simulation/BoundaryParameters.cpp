#include "simulation/BoundaryParameters.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "input/ValueText.hpp"

namespace nami {

void declareBoundaryParameters(Teuchos::ParameterList& valid, int dim)
{
  auto& boundaries =
      addSublist(valid, "Boundaries", "Boundary operators: sponge zone, outflow plane and a moving wall");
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
  auto& wall = addSublist(boundaries, "Moving Wall",
                          "A rigid wall moved by a prescribed displacement X(t) along Direction: the wall and dummy "
                          "particles of the scene inside the Region box (e.g. a piston wave maker, a tank's end "
                          "wall); their velocity enters the viscous term and the divergence, their acceleration the "
                          "wall pressure (doc/theory.md)");
  addBool(wall, "Enabled", false, "Whether the run has the moving wall");
  addPoint(wall, "Region Lower Corner", Teuchos::Array<double>(dim, 0.0), dim,
           "Lower corner of the box holding the wall and dummy particles that move (m)");
  addPoint(wall, "Region Upper Corner", Teuchos::Array<double>(dim, 0.0), dim, "Upper corner of that box (m)");
  Teuchos::Array<double> x(dim, 0.0);
  x[0] = 1.0;
  addPoint(wall, "Direction", x, dim, "The direction of the motion (normalised)");
  addEnum(wall, "Motion", "Solitary Wave Paddle", {"Solitary Wave Paddle", "Table"},
          "Solitary Wave Paddle: Goring's (1978) piston law for a solitary wave of Wave Height on Water Depth; "
          "Table: the displacement of Table File");
  addNumber(wall, "Wave Height", 0.03, 0.0, 1e9, "Solitary Wave Paddle: H of the wave (m)");
  addNumber(wall, "Water Depth", 0.15, 0.0, 1e9, "Solitary Wave Paddle: still-water depth d at the paddle (m)");
  addNumber(wall, "Start Time", 0.0, 0.0, 1e9, "Solitary Wave Paddle: when the paddle starts (s)");
  addString(wall, "Table File", "",
            "Table: rows 't X' (s, m; whitespace or commas, '#' comments), times increasing; X is taken from the "
            "first row's, the wall rests before the first and after the last; natural cubic spline between");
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

template <int Dim>
std::optional<MovingWallSettings<Dim>> movingWallFromParameters(const Teuchos::ParameterList& input)
{
  const auto& list = input.sublist("Boundaries").sublist("Moving Wall");
  if (!list.get<bool>("Enabled")) return std::nullopt;
  const std::string path = "Nami/Boundaries/Moving Wall";
  MovingWallSettings<Dim> s;
  const auto lower = list.get<Teuchos::Array<double>>("Region Lower Corner");
  const auto upper = list.get<Teuchos::Array<double>>("Region Upper Corner");
  const auto direction = list.get<Teuchos::Array<double>>("Direction");
  double norm = 0.0;
  for (int a = 0; a < Dim; ++a) {
    s.lower[a] = lower[a];
    s.upper[a] = upper[a];
    if (!(s.upper[a] > s.lower[a]))
      throw InputError("parameters '" + path + "/Region Lower Corner' and 'Region Upper Corner' on axis " +
                       std::to_string(a) + ": " + numberText(s.lower[a]) + " and " + numberText(s.upper[a]) +
                       "; accepted: Upper > Lower on every axis");
    norm += direction[a] * direction[a];
  }
  if (!(norm > 0.0)) throw InputError("parameter '" + path + "/Direction' is zero; accepted: a nonzero vector");
  for (int a = 0; a < Dim; ++a) s.direction[a] = direction[a] / std::sqrt(norm);
  if (list.get<std::string>("Motion") == "Table") {
    const std::string file = list.get<std::string>("Table File");
    if (file.empty())
      throw InputError("parameter '" + path + "/Table File' is empty; accepted: a file of rows 't X' (Motion = Table)");
    try {
      s.motion = std::make_shared<TabulatedMotion>(TabulatedMotion::fromFile(file));
    } catch (const std::runtime_error& e) {
      throw InputError("parameter '" + path + "/Table File': " + e.what() +
                       "; accepted: rows 't X' (s, m) with increasing times, at least two");
    }
  } else {
    const double H = list.get<double>("Wave Height"), d = list.get<double>("Water Depth");
    if (!(H > 0.0) || !(d > 0.0))
      throw InputError("parameters '" + path + "/Wave Height' and 'Water Depth' are " + numberText(H) + " and " +
                       numberText(d) + "; accepted: both > 0 (Motion = Solitary Wave Paddle)");
    const auto g = input.sublist("Physics").get<Teuchos::Array<double>>("Gravity");
    double g2 = 0.0;
    for (int a = 0; a < Dim; ++a) g2 += g[a] * g[a];
    if (!(g2 > 0.0))
      throw InputError("parameter '" + path +
                       "/Motion' = 'Solitary Wave Paddle' needs gravity; 'Nami/Physics/Gravity' "
                       "is zero; accepted: Motion = Table, or a nonzero Gravity");
    s.motion = std::make_shared<SolitaryWavePaddle>(H, d, std::sqrt(g2), list.get<double>("Start Time"));
  }
  return s;
}

template std::optional<MovingWallSettings<2>> movingWallFromParameters<2>(const Teuchos::ParameterList&);
template std::optional<MovingWallSettings<3>> movingWallFromParameters<3>(const Teuchos::ParameterList&);
template std::optional<OutflowPlane> outflowFromParameters<2>(const Teuchos::ParameterList&, const DomainSettings<2>&);
template std::optional<OutflowPlane> outflowFromParameters<3>(const Teuchos::ParameterList&, const DomainSettings<3>&);

}  // namespace nami
