#include "scene/SceneLayout.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "input/InputValidation.hpp"
#include "scene/TankWalls.hpp"
#include "scene/TerrainParameters.hpp"

namespace nami {

namespace {
template <int Dim>
Point<Dim> pointOf(const Teuchos::ParameterList& list, const std::string& name)
{
  const auto values = list.get<Teuchos::Array<double>>(name);
  Point<Dim> p;
  for (int a = 0; a < Dim; ++a) p[a] = values[a];
  return p;
}

// Six digits: extents rounded to whole spacings read 0.8, not 0.7999999999999999.
std::string lengthText(double x)
{
  std::ostringstream os;
  os << std::setprecision(6) << x;
  return os.str();
}

template <int Dim>
std::string text(const Point<Dim>& p)
{
  std::string t = "{";
  for (int a = 0; a < Dim; ++a) t += (a ? ", " : "") + lengthText(p[a]);
  return t + "}";
}

template <int Dim>
void requireBox(const Point<Dim>& lo, const Point<Dim>& hi, double minWidth, const std::string& path)
{
  for (int a = 0; a < Dim; ++a)
    if (!(hi[a] - lo[a] >= minWidth))
      throw InputError(path + ": the upper corner must exceed the lower corner by at least one Particle Spacing (" +
                       std::to_string(minWidth) + ") on every axis; axis " + std::to_string(a) + " has " +
                       std::to_string(lo[a]) + " and " + std::to_string(hi[a]));
}

template <int Dim>
bool inside(const Point<Dim>& p, const Point<Dim>& lo, const Point<Dim>& hi)
{
  for (int a = 0; a < Dim; ++a)
    if (p[a] < lo[a] || p[a] > hi[a]) return false;
  return true;
}

// The region a lattice box's particles fill: half a spacing around the first and the last.
template <int Dim>
AxisBox<Dim> filledRegion(const LatticeBox<Dim>& box)
{
  AxisBox<Dim> region{box.position(0), box.position(box.count() - 1)};
  for (int a = 0; a < Dim; ++a) {
    region.lower[a] -= 0.5 * box.spacing();
    region.upper[a] += 0.5 * box.spacing();
  }
  return region;
}

// The region the boxes from `first` on fill together (the obstacle's shell and core).
template <int Dim>
AxisBox<Dim> filledRegion(const std::vector<LatticeBox<Dim>>& boxes, std::size_t first)
{
  AxisBox<Dim> region = filledRegion(boxes[first]);
  for (std::size_t b = first + 1; b < boxes.size(); ++b) {
    const AxisBox<Dim> r = filledRegion(boxes[b]);
    for (int a = 0; a < Dim; ++a) {
      region.lower[a] = std::min(region.lower[a], r.lower[a]);
      region.upper[a] = std::max(region.upper[a], r.upper[a]);
    }
  }
  return region;
}

// A water column overlapping the obstacle puts fluid and wall particles on
// top of each other (the run blows up at its first step). Touching is fine;
// an overlap of up to a quarter spacing keeps particles 3/4 dx apart.
template <int Dim>
void requireClearOfObstacle(const AxisBox<Dim>& column, const AxisBox<Dim>& obstacle, double dx)
{
  for (int a = 0; a < Dim; ++a)
    if (std::min(column.upper[a], obstacle.upper[a]) - std::max(column.lower[a], obstacle.lower[a]) <= 0.25 * dx)
      return;
  throw InputError("'Nami/Scene/Water Column' " + text<Dim>(column.lower) + " - " + text<Dim>(column.upper) +
                   " overlaps 'Nami/Scene/Obstacle', whose particles fill " + text<Dim>(obstacle.lower) + " - " +
                   text<Dim>(obstacle.upper) +
                   " (its extent rounded to whole Particle Spacings); accepted: a water column clear of the "
                   "obstacle on some axis");
}

// The wave's depth is the water column's on the tank floor, and its crest stays inside the tank.
template <int Dim>
void requireWaveFitsTank(const SolitaryWave& wave, const Point<Dim>& tankLo, const Point<Dim>& tankHi,
                         const Point<Dim>& columnHi, double dx)
{
  constexpr int up = Dim - 1;
  const double still = columnHi[up] - tankLo[up];
  if (std::abs(wave.depth - still) > 0.5 * dx)
    throw InputError("parameter 'Nami/Scene/Solitary Wave/Depth' = " + lengthText(wave.depth) +
                     " is not the still-water depth of the tank, " + lengthText(still) +
                     " (the top of 'Nami/Scene/Water Column' minus the floor of 'Nami/Scene/Tank'); accepted: that "
                     "depth within half a Particle Spacing");
  if (columnHi[up] + wave.height > tankHi[up])
    throw InputError("parameter 'Nami/Scene/Solitary Wave/Height' = " + lengthText(wave.height) +
                     " raises the crest to " + lengthText(columnHi[up] + wave.height) +
                     ", above the rim of 'Nami/Scene/Tank' (" + lengthText(tankHi[up]) +
                     "); accepted: a crest below the rim");
}
}  // namespace

template <int Dim>
ParticleCounts SceneLayout<Dim>::counts() const
{
  ParticleCounts c;
  if (terrain) {
    c.fluid = terrain->counts().fluid;
    c.wall = terrain->counts().wall;
    c.dummy = terrain->counts().dummy;
  }
  for (const auto& box : boxes) {
    if (box.kind() == ParticleKind::Fluid) c.fluid += box.count();
    if (box.kind() == ParticleKind::Wall) c.wall += box.count();
    if (box.kind() == ParticleKind::Dummy) c.dummy += box.count();
  }
  return c;
}

template <int Dim>
std::string SceneLayout<Dim>::solidContaining(const Point<Dim>& p, double margin) const
{
  if (obstacle) {
    bool in = true;
    for (int a = 0; a < Dim; ++a) in = in && p[a] > obstacle->lower[a] + margin && p[a] < obstacle->upper[a] - margin;
    if (in)
      return "the obstacle 'Nami/Scene/Obstacle' (" + text<Dim>(obstacle->lower) + " - " + text<Dim>(obstacle->upper) +
             ")";
  }
  if (tankInner) {
    constexpr int up = Dim - 1;
    bool inWalls = p[up] > tankInner->lower[up] - wallThickness && p[up] <= tankInner->upper[up];
    bool inFluidSide = p[up] >= tankInner->lower[up] - margin;
    for (int a = 0; a < up; ++a) {
      inWalls = inWalls && p[a] > tankInner->lower[a] - wallThickness && p[a] < tankInner->upper[a] + wallThickness;
      inFluidSide = inFluidSide && p[a] >= tankInner->lower[a] - margin && p[a] <= tankInner->upper[a] + margin;
    }
    if (inWalls && !inFluidSide)
      return "the wall of the tank 'Nami/Scene/Tank' (inner box " + text<Dim>(tankInner->lower) + " - " +
             text<Dim>(tankInner->upper) + ", walls " + lengthText(wallThickness) + " m thick)";
  }
  return "";
}

template <int Dim>
SceneLayout<Dim> sceneLayout(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& sceneList,
                             const Kernel<Dim>& kernel)
{
  SceneLayout<Dim> layout;
  const double dx = sceneList.get<double>("Particle Spacing");
  layout.spacing = dx;
  const std::string type = sceneList.get<std::string>("Type");
  if (sceneList.get<std::string>("Initial Pressure") == "Exact" && type != "Drop")
    throw InputError(
        "parameter 'Nami/Scene/Initial Pressure' = 'Exact' needs a scene with an exact solution, and "
        "Type '" +
        type + "' has none; accepted with Type 'Drop' only");
  layout.solitaryWave = solitaryWaveFromParameters(sceneList);
  auto& boxes = layout.boxes;
  if (type == "Block") {
    const auto& block = sceneList.sublist("Block");
    const auto lo = pointOf<Dim>(block, "Lower Corner"), hi = pointOf<Dim>(block, "Upper Corner");
    requireBox<Dim>(lo, hi, dx, "Nami/Scene/Block");
    boxes.emplace_back(lo, hi, dx, ParticleKind::Fluid);
  } else if (type == "Drop") {
    layout.drop = dropFromParameters<Dim>(sceneList.sublist("Drop"), dx);
    appendDropLattice<Dim>(boxes, layout.drop, dx);
  } else if (type == "Terrain") {
    const TerrainSettings<Dim> settings = terrainFromParameters<Dim>(sceneList.sublist("Terrain"));
    int layers = settings.wallLayers;
    if (layers == 0) layers = static_cast<int>(std::ceil(kernel.support() / dx - 1e-9));
    const double level = settings.stillWaterLevel;
    SurfaceElevation<Dim> surface = [level](const Point<Dim - 1>&) { return level; };
    if (layout.solitaryWave) {  // the fill follows the wave's raised surface (along axis 0)
      layout.solitaryWave->stillLevel = level;
      surface = [wave = *layout.solitaryWave](const Point<Dim - 1>& p) { return wave.surface(p[0]); };
    }
    layout.terrain = std::make_shared<const TerrainLattice<Dim>>(comm, settings, dx, layers, surface);
    if (!settings.buildingsFile.empty()) {
      const long long features = layout.terrain->buildingFeatures(), standing = layout.terrain->buildingsStanding();
      std::string note = std::to_string(standing) + " of the " + std::to_string(features) +
                         " buildings of 'Nami/Scene/Terrain/Buildings/File' ('" + settings.buildingsFile +
                         "') stand on the lattice";
      if (standing < features)
        note += "; the other " + std::to_string(features - standing) +
                " cover no column centre (smaller than a particle spacing, or outside the footprint)";
      layout.notes.push_back(note);
    }
    if (!settings.structureFiles.empty()) {
      const long long files = layout.terrain->structureFiles(), standing = layout.terrain->structuresStanding();
      std::string note = std::to_string(standing) + " of the " + std::to_string(files) +
                         " structures of 'Nami/Scene/Terrain/Structures/Files' have particles on the lattice";
      if (standing < files)
        note += "; the other " + std::to_string(files - standing) +
                " lie outside the footprint, under the bed, or between the lattice's nodes";
      layout.notes.push_back(note);
    }
    layout.wallThickness = layers * dx;
    layout.latticeEnd = layout.terrain->counts().total();
  } else {
    const auto& tank = sceneList.sublist("Tank");
    const auto& column = sceneList.sublist("Water Column");
    const auto tankLo = pointOf<Dim>(tank, "Inner Lower Corner");
    auto tankHi = pointOf<Dim>(tank, "Inner Upper Corner");
    auto lo = pointOf<Dim>(column, "Lower Corner"), hi = pointOf<Dim>(column, "Upper Corner");
    requireBox<Dim>(tankLo, tankHi, dx, "Nami/Scene/Tank");
    requireBox<Dim>(lo, hi, dx, "Nami/Scene/Water Column");
    if (!inside<Dim>(lo, tankLo, tankHi) || !inside<Dim>(hi, tankLo, tankHi))
      throw InputError("Nami/Scene/Water Column: the column must lie inside the tank's inner box");
    if (layout.solitaryWave) requireWaveFitsTank<Dim>(*layout.solitaryWave, tankLo, tankHi, hi, dx);
    // One lattice for the tank: every box's faces on the nearest plane
    // tankLo + n dx, so that walls, water and obstacle tile with no seam. A
    // box whose extent is not a whole number of spacings would otherwise end
    // off its neighbours' lattice, and at a corner leave a gap between two
    // walls' particles through which fluid leaks.
    auto snap = [&](const std::string& path, Point<Dim> p) {
      const Point<Dim> given = p;
      for (int a = 0; a < Dim; ++a) p[a] = tankLo[a] + std::round((p[a] - tankLo[a]) / dx) * dx;
      for (int a = 0; a < Dim; ++a)
        if (std::abs(p[a] - given[a]) > 1e-9 * dx) {
          layout.notes.push_back("'" + path + "' " + text<Dim>(given) + " is placed at " + text<Dim>(p) +
                                 ", on the tank's lattice");
          break;
        }
      return p;
    };
    tankHi = snap("Nami/Scene/Tank/Inner Upper Corner", tankHi);
    lo = snap("Nami/Scene/Water Column/Lower Corner", lo);
    hi = snap("Nami/Scene/Water Column/Upper Corner", hi);
    if (layout.solitaryWave) {
      layout.solitaryWave->stillLevel = hi[Dim - 1];
      appendSolitaryWaveColumn<Dim>(boxes, *layout.solitaryWave, lo, hi, dx);
    } else {
      boxes.emplace_back(lo, hi, dx, ParticleKind::Fluid);
    }
    const AxisBox<Dim> fluid = filledRegion(boxes, 0);
    int layers = tank.get<int>("Wall Layers");
    if (layers == 0) layers = static_cast<int>(std::ceil(kernel.support() / dx - 1e-9));
    appendTankWalls<Dim>(boxes, tankLo, tankHi, layers, dx);
    layout.tankInner = AxisBox<Dim>{tankLo, tankHi};
    layout.wallThickness = layers * dx;
    const auto& obstacle = sceneList.sublist("Obstacle");
    if (obstacle.get<bool>("Enabled")) {
      auto oLo = pointOf<Dim>(obstacle, "Lower Corner"), oHi = pointOf<Dim>(obstacle, "Upper Corner");
      requireBox<Dim>(oLo, oHi, dx, "Nami/Scene/Obstacle");
      oLo = snap("Nami/Scene/Obstacle/Lower Corner", oLo);
      oHi = snap("Nami/Scene/Obstacle/Upper Corner", oHi);
      const std::size_t first = boxes.size();
      appendSolidBox<Dim>(boxes, oLo, oHi, dx);
      layout.obstacle = filledRegion(boxes, first);
      requireClearOfObstacle<Dim>(fluid, *layout.obstacle, dx);
    }
  }
  for (const auto& box : boxes) layout.latticeEnd += box.count();
  layout.extras = extraParticlesFromParameters<Dim>(sceneList.sublist("Extra Fluid Particles"));
  requireClearOfLattice<Dim>(layout.extras, boxes);
  appendExtraParticles<Dim>(boxes, layout.extras, dx);
  return layout;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(SceneLayout)
template SceneLayout<2> sceneLayout<2>(const Teuchos::Comm<int>&, const Teuchos::ParameterList&, const Kernel<2>&);
template SceneLayout<3> sceneLayout<3>(const Teuchos::Comm<int>&, const Teuchos::ParameterList&, const Kernel<3>&);

}  // namespace nami
