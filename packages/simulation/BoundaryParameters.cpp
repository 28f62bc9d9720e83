#include "simulation/BoundaryParameters.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "input/ValueText.hpp"

namespace nami {

namespace {
struct OpenBoundaryKind {
  const char* name;
  const char* doc;
  int side;
};
const OpenBoundaryKind openBoundaryKinds[] = {
    {"Inflow",
     "An open boundary where water comes in with a prescribed surface elevation eta(t) and velocity u(t) "
     "(Series File), through a buffer of boundary particles behind the plane that carries that motion; buffer "
     "particles crossing the plane become fluid, new ones fill the buffer as the level needs (doc/theory.md)",
     1},
    {"Open Outlet",
     "An open boundary like Inflow at the channel's far end: fluid crossing the plane joins the buffer, which "
     "moves with the prescribed velocity and holds the prescribed level, and is discarded behind it",
     -1}};
}  // namespace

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
  auto& contact = addSublist(boundaries, "Wall Contact",
                             "ISPH and EISPH: a fluid particle closer than Distance to a wall or dummy particle "
                             "(not an open boundary's buffer) and approaching the wall loses the approaching part "
                             "of its velocity along the wall's normal, so that fluid the pressure does not stop "
                             "(splash at P = 0, a fast jet) cannot pass through the wall layers "
                             "(operators/WallContact.hpp, doc/theory.md)");
  addNumber(contact, "Distance", 0.75, 0.0, 1.0,
            "The contact distance in particle spacings; 0 = no contact condition; to close a wall face it must "
            "exceed 1/sqrt(2) in 3D and 1/2 in 2D (the gaps of the wall lattice), and fluid at rest sits at 1");
  addNumber(contact, "Restitution", 0.0, 0.0, 1.0,
            "e: the approaching normal velocity becomes -e times itself (0: stopped, 1: reflected)");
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
  for (const auto& [name, doc, side] : openBoundaryKinds) {
    auto& open = addSublist(boundaries, name, doc);
    addBool(open, "Enabled", false, "Whether the run has this open boundary");
    addInteger(open, "Axis", 0, 0, dim - 2, "The horizontal axis normal to the plane");
    addNumber(open, "Position", 0.0, -1e9, 1e9, "The plane's coordinate on Axis (m)");
    addInteger(open, "Side", side, -1, 1,
               "+1: the fluid lies above Position and the buffer below it; -1: the opposite");
    addInteger(open, "Buffer Layers", 0, 0, 100,
               "The buffer's thickness in particle spacings; 0: as many as the kernel support needs");
    addNumber(open, "Bed Elevation", 0.0, -1e9, 1e9, "z_b, the bed under the buffer (m); the bed must be flat there");
    addNumber(open, "Still Water Level", 0.1, -1e9, 1e9, "z_0, the still-water level (m); d = z_0 - z_b");
    addString(open, "Series File", "",
              "Rows 't eta' or 't eta u' (s, m, m/s; whitespace or commas, '#' comments), times increasing: the "
              "surface elevation above Still Water Level and the depth-uniform velocity along +Axis; without u, u "
              "= eta sqrt(g / (d + eta)); natural cubic splines, held at the end values outside the table");
    addPoint(open, "Lateral Range", Teuchos::Array<double>(2, 0.0), 2,
             "3D: the buffer's extent along the other horizontal axis (m); ignored in 2D");
  }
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

template <int Dim>
std::vector<OpenBoundarySettings<Dim>> openBoundariesFromParameters(const Teuchos::ParameterList& input,
                                                                    const DomainSettings<Dim>& domain, double spacing,
                                                                    double support, double referenceDensity)
{
  std::vector<OpenBoundarySettings<Dim>> result;
  const auto g = input.sublist("Physics").get<Teuchos::Array<double>>("Gravity");
  double g2 = 0.0;
  for (int a = 0; a < Dim; ++a) g2 += g[a] * g[a];
  for (const auto& kind : openBoundaryKinds) {
    const auto& list = input.sublist("Boundaries").sublist(kind.name);
    if (!list.get<bool>("Enabled")) continue;
    const std::string path = std::string("Nami/Boundaries/") + kind.name;
    OpenBoundarySettings<Dim> s;
    s.path = path;
    s.label = static_cast<int>(result.size()) + 1;
    s.axis = list.get<int>("Axis");
    s.position = list.get<double>("Position");
    s.side = list.get<int>("Side");
    s.bed = list.get<double>("Bed Elevation");
    s.level = list.get<double>("Still Water Level");
    s.spacing = spacing;
    s.referenceDensity = referenceDensity;
    s.gravity = std::sqrt(g2);
    if (s.side == 0) throw InputError("parameter '" + path + "/Side' = 0 is not accepted; accepted: 1, -1");
    if (!(g2 > 0.0))
      throw InputError("parameter '" + path +
                       "/Enabled' = true needs gravity; 'Nami/Physics/Gravity' is zero; "
                       "accepted: a nonzero Gravity");
    const int needed = static_cast<int>(std::ceil(support / spacing - 1e-9));
    const int layers = list.get<int>("Buffer Layers");
    if (layers != 0 && layers < needed)
      throw InputError("parameter '" + path + "/Buffer Layers' = " + std::to_string(layers) +
                       " is thinner than the kernel support (" + numberText(support) +
                       " m = " + std::to_string(needed) + " layers); accepted: 0 (as many as it needs) or at least " +
                       std::to_string(needed));
    s.layers = layers == 0 ? needed : layers;
    if (!(s.level > s.bed))
      throw InputError("parameters '" + path + "/Still Water Level' = " + numberText(s.level) +
                       " and 'Bed Elevation' = " + numberText(s.bed) + "; accepted: a level above the bed");
    const double lo = domain.lower[s.axis], hi = domain.upper[s.axis];
    const double back = s.position - s.side * (s.thickness() + spacing);
    if (!(std::min(back, s.position) > lo && std::max(back, s.position) < hi))
      throw InputError("parameter '" + path + "/Position' = " + numberText(s.position) +
                       ": the plane and its buffer (" + numberText(std::min(back, s.position)) + " to " +
                       numberText(std::max(back, s.position)) + " on axis " + std::to_string(s.axis) +
                       ") must lie inside the Domain ('Nami/Domain': " + numberText(lo) + " to " + numberText(hi) +
                       "); accepted: a position that leaves room for " + std::to_string(s.layers) +
                       " + 1 layers on the buffer's side");
    if (Dim == 3) {
      const auto range = list.get<Teuchos::Array<double>>("Lateral Range");
      s.lateralLower = range[0];
      s.lateralUpper = range[1];
      const int lateral = 1 - s.axis;
      if (!(s.lateralUpper - s.lateralLower >= spacing) || s.lateralLower < domain.lower[lateral] ||
          s.lateralUpper > domain.upper[lateral])
        throw InputError("parameter '" + path + "/Lateral Range' = {" + numberText(s.lateralLower) + ", " +
                         numberText(s.lateralUpper) +
                         "}; accepted: at least one spacing wide, inside the Domain on "
                         "axis " +
                         std::to_string(lateral) + " (" + numberText(domain.lower[lateral]) + " to " +
                         numberText(domain.upper[lateral]) + ")");
    }
    const std::string file = list.get<std::string>("Series File");
    if (file.empty())
      throw InputError("parameter '" + path + "/Series File' is empty; accepted: a file of rows 't eta' or 't eta u'");
    try {
      s.series = std::make_shared<InflowSeries>(InflowSeries::fromFile(file, s.depth(), s.gravity));
    } catch (const std::runtime_error& e) {
      throw InputError("parameter '" + path + "/Series File': " + e.what() +
                       "; accepted: rows 't eta' or 't eta u' (s, m, m/s) with increasing times, at least two, "
                       "d + eta > 0");
    }
    const double top = s.level + s.series->elevationRange().second + spacing;
    const int vertical = Dim - 1;
    if (s.bed - spacing < domain.lower[vertical] || top > domain.upper[vertical])
      throw InputError("parameters '" + path + "/Bed Elevation' and 'Series File': the buffer's water (" +
                       numberText(s.bed) + " to " + numberText(top - spacing) +
                       ") must lie inside the Domain "
                       "('Nami/Domain': " +
                       numberText(domain.lower[vertical]) + " to " + numberText(domain.upper[vertical]) +
                       " vertically) with a spacing to spare");
    result.push_back(std::move(s));
  }
  return result;
}

template std::vector<OpenBoundarySettings<2>> openBoundariesFromParameters<2>(const Teuchos::ParameterList&,
                                                                              const DomainSettings<2>&, double, double,
                                                                              double);
template std::vector<OpenBoundarySettings<3>> openBoundariesFromParameters<3>(const Teuchos::ParameterList&,
                                                                              const DomainSettings<3>&, double, double,
                                                                              double);
template std::optional<MovingWallSettings<2>> movingWallFromParameters<2>(const Teuchos::ParameterList&);
template std::optional<MovingWallSettings<3>> movingWallFromParameters<3>(const Teuchos::ParameterList&);
template std::optional<OutflowPlane> outflowFromParameters<2>(const Teuchos::ParameterList&, const DomainSettings<2>&);
template std::optional<OutflowPlane> outflowFromParameters<3>(const Teuchos::ParameterList&, const DomainSettings<3>&);

}  // namespace nami
