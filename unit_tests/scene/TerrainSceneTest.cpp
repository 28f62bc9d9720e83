// Particles on terrain (Scene/Type = Terrain): a 2D profile and a 3D raster,
// each with a flat stretch, a 45-degree slope and a near-vertical face.
// Checked against the bed computed here from the same function: no fluid
// particle below the bed and fluid on every lattice node between the bed and
// the still water; watertight walls (every lattice node below the bed within
// the kernel support of a lattice node above it, where fluid can be, holds a
// wall or dummy particle); Wall on the solid nodes next to a node above the
// bed, Dummy on the others; the layout's counts (the memory estimate) those
// of the built particles; and the same IDs, kinds and positions, bit for
// bit, as the scene built by one rank alone.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <tuple>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "SceneTestSupport.hpp"
#include "common/MeshFiles.hpp"
#include "core/RawMpi.hpp"
#include "scene/SceneLayout.hpp"

namespace {
using namespace nami;
using testing::numbers;

// The still water level is no whole number of half spacings from the bed's kinks: no node lies on the bed.
constexpr double dx = 0.05, stillWater = 0.063, wallTop = 0.15;

// The bed of both scenes along x (raster coordinates less the offset): flat
// at -0.3 to x = 0.2, up at 45 degrees to 0 at x = 0.5, down a face of slope
// 12.5 (85 degrees) to -0.25 at x = 0.52, flat beyond; in 3D tilted by 0.1 y.
double bedProfile(double x)
{
  if (x <= 0.2) return -0.3;
  if (x <= 0.5) return -0.3 + (x - 0.2);
  if (x <= 0.52) return -12.5 * (x - 0.5);
  return -0.25;
}

const double offsetX = 1000.0, offsetY = 2000.0;  // large raster coordinates, made local by Offset

// The 3D raster as an ESRI ASCII grid at 0.02 m: the kinks of bedProfile lie
// on nodes, so bilinear interpolation of the nodes is the function itself.
// The initial surface elevation above still water of the surface raster:
// 0.1 (0.4 - x) up to x = 0.4 (a node), 0 beyond.
double surfaceRise(double x)
{
  return x < 0.4 ? 0.1 * (0.4 - x) : 0.0;
}

std::string writeRaster(int nodataI = -1, bool surface = false)
{
  const int columns = 41, rows = 16;
  const std::string path = "terrain_scene_" + std::to_string(Teuchos::DefaultComm<int>::getComm()->getRank()) +
                           (surface ? "_surface.asc" : "_bed.asc");
  std::ofstream out(path);
  char text[64];
  out << "ncols " << columns << "\nnrows " << rows << "\nxllcenter " << offsetX << "\nyllcenter " << offsetY
      << "\ncellsize 0.02\nNODATA_value -9999\n";
  for (int j = rows - 1; j >= 0; --j) {
    for (int i = 0; i < columns; ++i) {
      const double value = surface ? surfaceRise(0.02 * i) : bedProfile(0.02 * i) + 0.1 * (0.02 * j);
      std::snprintf(text, sizeof text, " %.17g", i == nodataI ? -9999.0 : value);
      out << text;
    }
    out << "\n";
  }
  return path;
}

Teuchos::ParameterList terrainScene(int dim, const std::string& file)
{
  Teuchos::ParameterList scene("Scene");
  scene.set("Type", std::string("Terrain"));
  scene.set("Particle Spacing", dx);
  auto& t = scene.sublist("Terrain");
  if (dim == 2) {
    t.set("Profile X", numbers({0.0, 0.2, 0.5, 0.52, 0.8}));
    t.set("Profile Z", numbers({-0.3, -0.3, 0.0, -0.25, -0.25}));
  } else {
    t.set("File", file);
    t.set("Offset", numbers({offsetX, offsetY, 0.0}));
  }
  t.set("Still Water Level", stillWater);
  t.set("Side Walls", true);
  t.set("Wall Top", wallTop);
  return scene;
}

template <int Dim>
double bedAt(const Point<Dim>& x)
{
  return bedProfile(x[0]) + (Dim == 3 ? 0.1 * x[1] : 0.0);
}

constexpr int layers = 3;  // ceil(support / dx) with h = 1.5 dx, Wendland C2 (support 2h)

template <int Dim>
using Node = std::array<long long, Dim>;

// `surface`: the elevation the fluid reaches at a position (the still water level unless given).
// The buildings of the 3D scene with buildings, local coordinates (the
// GeoJSON file holds them in raster coordinates):
//  0: the rectangle [0.33, 0.47] x [0.08, 0.22] on the slope, 0.2 high: its
//     column centres (0.375 | 0.425, 0.125 | 0.175) have their lowest bed,
//     -0.3 + 0.175 + 0.0125, at (0.375, 0.125), so its roof is at 0.0875,
//     above the water;
//  1: an L over the flat bed, the union of [0.6, 0.78] x [0.02, 0.12] and
//     [0.6, 0.68] x [0.02, 0.28], roof elevation 0.03 (given, under the
//     still water), a height given too (the roof wins);
//  2: the square [0.13, 0.16]^2, between column centres: it stands on none.
const char* buildingsGeoJson = R"({
  "type": "FeatureCollection",
  "crs": {"type": "name", "properties": {"name": "local"}},
  "features": [
    {"type": "Feature", "id": "slope", "properties": {"height": 0.2},
     "geometry": {"type": "Polygon", "coordinates": [[[1000.33, 2000.08], [1000.47, 2000.08], [1000.47, 2000.22],
                                                     [1000.33, 2000.22], [1000.33, 2000.08]]]}},
    {"type": "Feature", "id": "ell", "properties": {"height": 5, "roof": 0.03},
     "geometry": {"type": "Polygon", "coordinates": [[[1000.6, 2000.02], [1000.78, 2000.02], [1000.78, 2000.12],
                                                     [1000.68, 2000.12], [1000.68, 2000.28], [1000.6, 2000.28]]]}},
    {"type": "Feature", "properties": {"height": "1.0"},
     "geometry": {"type": "Polygon", "coordinates": [[[1000.13, 2000.13], [1000.16, 2000.13], [1000.16, 2000.16],
                                                     [1000.13, 2000.16]]]}}
  ]
})";

// The roof over a horizontal position and the building's index, or -infinity and -1.
double testRoofAt(const Point<3>& x, int& which)
{
  auto in = [&](double x0, double x1, double y0, double y1) {
    return x[0] >= x0 && x[0] <= x1 && x[1] >= y0 && x[1] <= y1;
  };
  which = -1;
  if (in(0.33, 0.47, 0.08, 0.22)) {
    which = 0;
    return -0.3 + 0.175 + 0.0125 + 0.2;
  }
  if (in(0.6, 0.78, 0.02, 0.12) || in(0.6, 0.68, 0.02, 0.28)) {
    which = 1;
    return 0.03;
  }
  return -HUGE_VAL;
}

// 1 + the building of every particle, by ID, over all ranks; empty without the field.
template <int Dim>
std::map<GlobalId, int> gatherBuildings(const ParticleSet<Dim>& particles)
{
  std::map<GlobalId, int> tags;
  if (!particles.hasField(fields::building)) return tags;
  const ConstFieldView b = particles.field(fields::building);
  std::vector<double> mine;
  for (int i = 0; i < particles.numOwned(); ++i) {
    mine.push_back(static_cast<double>(particles.id(i)));
    mine.push_back(b(i));
  }
  MPI_Comm comm = rawMpiComm(*particles.comm());
  int size = 0, count = static_cast<int>(mine.size());
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(size), offsets(size + 1, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  std::vector<double> flat(offsets[size]);
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, flat.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
  for (std::size_t k = 0; k < flat.size(); k += 2) tags[static_cast<GlobalId>(flat[k])] = static_cast<int>(flat[k + 1]);
  return tags;
}

// `surface`: the elevation the fluid reaches at a position (the still water
// level unless given); `roofAt`: the buildings (testRoofAt), or none;
// `structureAt`: whether a point lies inside a structure, and which.
template <int Dim>
void checkTerrainScene(const Teuchos::ParameterList& given, Teuchos::FancyOStream& out, bool& success,
                       double (*surface)(const Point<Dim>&) = nullptr,
                       double (*roofAt)(const Point<Dim>&, int&) = nullptr,
                       bool (*structureAt)(const Point<Dim>&, int&) = nullptr)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const Teuchos::ParameterList scene = testing::validatedScene(given, Dim);
  const Kernel<Dim> kernel(KernelType::WendlandC2, 1.5 * dx);
  const double support = kernel.support();
  const SceneLayout<Dim> layout = sceneLayout<Dim>(*comm, scene, kernel);
  const auto particles = buildScene<Dim>(comm, scene, kernel);
  const auto all = testing::gatherScene(*particles);
  const auto tags = gatherBuildings(*particles);
  TEST_EQUALITY(tags.empty(), roofAt == nullptr && structureAt == nullptr);

  // The footprint [0, 0.8] x [0, 0.3] holds 16 x 6 columns, the walls 3 more on every side.
  const std::array<long long, 2> columns{16, 6};
  auto position = [&](const Node<Dim>& n) {
    Point<Dim> x{};
    for (int a = 0; a + 1 < Dim; ++a) x[a] = (static_cast<double>(n[a]) + 0.5) * dx;
    x[Dim - 1] = stillWater + (static_cast<double>(n[Dim - 1]) + 0.5) * dx;
    return x;
  };
  auto inFootprint = [&](const Node<Dim>& n) {
    for (int a = 0; a + 1 < Dim; ++a)
      if (n[a] < 0 || n[a] >= columns[a]) return false;
    return true;
  };
  auto inGrid = [&](const Node<Dim>& n) {
    for (int a = 0; a + 1 < Dim; ++a)
      if (n[a] < -layers || n[a] >= columns[a] + layers) return false;
    return true;
  };
  // Above the bed: where fluid can be. Around the footprint the bed is the
  // side walls' top, or without them the bed at the nearest footprint point.
  const bool sideWalls = scene.sublist("Terrain").get<bool>("Side Walls");
  const std::array<double, 2> footprintEnd{0.8, 0.3};
  auto aboveBed = [&](const Node<Dim>& n) {
    Point<Dim> x = position(n);
    if (!inFootprint(n) && sideWalls) return x[Dim - 1] >= wallTop;
    int which = -1;
    if (roofAt && inFootprint(n) && x[Dim - 1] < roofAt(x, which)) return false;
    if (structureAt && inFootprint(n) && structureAt(x, which)) return false;  // not open
    for (int a = 0; a + 1 < Dim; ++a) x[a] = std::min(std::max(x[a], 0.0), footprintEnd[a]);
    return position(n)[Dim - 1] >= bedAt<Dim>(x);
  };

  std::map<Node<Dim>, ParticleKind> occupied;
  ParticleCounts built;
  int offLattice = 0, fluidBelowBed = 0;
  for (const auto& row : all.rows) {
    Node<Dim> n{};
    for (int a = 0; a + 1 < Dim; ++a) n[a] = std::llround(row.x[a] / dx - 0.5);
    n[Dim - 1] = std::llround((row.x[Dim - 1] - stillWater) / dx - 0.5);
    const Point<Dim> p = position(n);
    for (int a = 0; a < Dim; ++a) offLattice += std::abs(p[a] - row.x[a]) > 1e-9;
    const auto kind = static_cast<ParticleKind>(static_cast<int>(row.kind));
    occupied[n] = kind;
    if (kind == ParticleKind::Fluid) {
      ++built.fluid;
      fluidBelowBed += !aboveBed(n) || !inFootprint(n);
    } else {
      (kind == ParticleKind::Wall ? built.wall : built.dummy) += 1;
    }
  }
  TEST_EQUALITY_CONST(offLattice, 0);
  TEST_EQUALITY(static_cast<std::size_t>(occupied.size()), all.rows.size());  // one particle per node
  TEST_EQUALITY_CONST(fluidBelowBed, 0);

  // Every node of the footprint between the bed and the still water is fluid;
  // within the support of every node above the bed (up to the wall tops),
  // every node below the bed is solid.
  const long long lowest = std::llround((-0.3 - stillWater) / dx) - 2 * layers;
  const long long highest = std::llround((wallTop - stillWater) / dx);
  long long expectedFluid = 0, holes = 0, checked = 0;
  Node<Dim> n{};
  std::array<long long, Dim> from{}, to{};
  for (int a = 0; a + 1 < Dim; ++a) {
    from[a] = 0;
    to[a] = columns[a] - 1;
  }
  from[Dim - 1] = lowest;
  to[Dim - 1] = highest;
  n = from;
  while (true) {
    if (aboveBed(n)) {
      const bool wet = position(n)[Dim - 1] < (surface ? surface(position(n)) : stillWater);
      expectedFluid += wet;
      if (wet) {
        auto it = occupied.find(n);
        holes += it == occupied.end() || it->second != ParticleKind::Fluid;
      }
      Node<Dim> d{};
      d.fill(-layers);
      while (true) {
        Node<Dim> s = n;
        double r2 = 0.0;
        for (int a = 0; a < Dim; ++a) {
          s[a] += d[a];
          r2 += static_cast<double>(d[a] * d[a]) * dx * dx;
        }
        if (r2 < support * support && inGrid(s) && !aboveBed(s)) {
          ++checked;
          auto it = occupied.find(s);
          if (it == occupied.end() || it->second == ParticleKind::Fluid) {
            if (holes < 5) out << "hole below the bed at " << position(s)[0] << ", " << position(s)[Dim - 1] << "\n";
            ++holes;
          }
        }
        int a = 0;
        while (a < Dim && ++d[a] > layers) d[a++] = -layers;
        if (a == Dim) break;
      }
    }
    int a = 0;
    while (a < Dim && ++n[a] > to[a]) {
      n[a] = from[a];
      ++a;
    }
    if (a == Dim) break;
  }
  out << checked << " solid nodes checked within the support of nodes above the bed; " << holes << " holes\n";
  TEST_COMPARE(checked, >, 0);
  TEST_EQUALITY_CONST(holes, 0);
  TEST_EQUALITY(built.fluid, static_cast<GlobalId>(expectedFluid));

  // Wall: a solid node with a node above the bed next to it along an axis.
  int wrongKind = 0;
  for (const auto& [node, kind] : occupied) {
    if (kind == ParticleKind::Fluid) continue;
    bool touches = false;
    for (int a = 0; a < Dim; ++a)
      for (int s : {-1, 1}) {
        Node<Dim> m = node;
        m[a] += s;
        touches = touches || (inGrid(m) && aboveBed(m));
      }
    wrongKind += touches != (kind == ParticleKind::Wall);
  }
  TEST_EQUALITY_CONST(wrongKind, 0);

  // Nothing deeper than the wall thickness: every solid node lies within
  // layers dx of a node above the bed.
  int tooDeep = 0;
  for (const auto& [node, kind] : occupied) {
    if (kind == ParticleKind::Fluid) continue;
    bool near = false;
    Node<Dim> d{};
    d.fill(-layers);
    while (!near) {
      Node<Dim> s = node;
      long long r2 = 0;
      for (int a = 0; a < Dim; ++a) {
        s[a] += d[a];
        r2 += d[a] * d[a];
      }
      near = r2 <= layers * layers && inGrid(s) && aboveBed(s);
      int a = 0;
      while (a < Dim && ++d[a] > layers) d[a++] = -layers;
      if (a == Dim) break;
    }
    tooDeep += !near;
  }
  TEST_EQUALITY_CONST(tooDeep, 0);

  // A building's particles: the solid nodes of its columns at or above the
  // ground (the terrain's bed); a structure's: the solid nodes inside it
  // above the ground; every other particle belongs to none.
  if (roofAt || structureAt) {
    std::map<int, int> perBuilding;
    int wrongTag = 0;
    for (const auto& row : all.rows) {
      Node<Dim> n{};
      for (int a = 0; a + 1 < Dim; ++a) n[a] = std::llround(row.x[a] / dx - 0.5);
      int which = -1;
      const bool solid = static_cast<int>(row.kind) != static_cast<int>(ParticleKind::Fluid);
      if (inFootprint(n) && roofAt) roofAt(row.x, which);
      if (inFootprint(n) && structureAt && !structureAt(row.x, which)) which = -1;
      const int expected = solid && which >= 0 && row.x[Dim - 1] >= bedAt<Dim>(row.x) ? which + 1 : 0;
      const auto it = tags.find(row.id);
      wrongTag += it == tags.end() || it->second != expected;
      ++perBuilding[expected];
    }
    out << "building particles: " << perBuilding[1] << " and " << perBuilding[2] << "\n";
    TEST_EQUALITY_CONST(wrongTag, 0);
    TEST_COMPARE(perBuilding[1], >, 0);
    if (roofAt) TEST_COMPARE(perBuilding[2], >, 0);
    TEST_EQUALITY_CONST(perBuilding.count(3), 0);
  }

  const ParticleCounts counted = layout.counts();
  out << "layout: " << counted.fluid << " fluid, " << counted.wall << " wall, " << counted.dummy << " dummy\n";
  TEST_EQUALITY(counted.fluid, built.fluid);
  TEST_EQUALITY(counted.wall, built.wall);
  TEST_EQUALITY(counted.dummy, built.dummy);
  TEST_EQUALITY(layout.latticeEnd, counted.total());

  // The scene one rank builds alone: the same IDs, kinds and positions.
  const auto serial = testing::gatherScene(*buildScene<Dim>(testing::selfComm(comm), scene, kernel));
  TEST_EQUALITY(serial.rows.size(), all.rows.size());
  int differ = 0;
  for (std::size_t k = 0; k < std::min(serial.rows.size(), all.rows.size()); ++k)
    differ += serial.rows[k].id != all.rows[k].id || serial.rows[k].kind != all.rows[k].kind ||
              serial.rows[k].x != all.rows[k].x || all.rows[k].id != static_cast<GlobalId>(k);
  TEST_EQUALITY_CONST(differ, 0);
}

std::string errorOf(int dim, const Teuchos::ParameterList& scene)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  try {
    if (dim == 2)
      testing::buildTestScene<2>(comm, scene);
    else
      testing::buildTestScene<3>(comm, scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& message, const std::string& part)
{
  return message.find(part) != std::string::npos;
}
}  // namespace

TEUCHOS_UNIT_TEST(TerrainScene, ProfileSlopeAndFace2D)
{
  checkTerrainScene<2>(terrainScene(2, ""), out, success);
}

TEUCHOS_UNIT_TEST(TerrainScene, OpenEndsContinueTheBed)
{
  // Without side walls the ring continues the bed: a floor, no walls.
  Teuchos::ParameterList scene = terrainScene(2, "");
  scene.sublist("Terrain").set("Side Walls", false);
  checkTerrainScene<2>(scene, out, success);
  const std::string file = writeRaster();
  Teuchos::ParameterList scene3 = terrainScene(3, file);
  scene3.sublist("Terrain").set("Side Walls", false);
  checkTerrainScene<3>(scene3, out, success);
  std::remove(file.c_str());
}

TEUCHOS_UNIT_TEST(TerrainScene, RasterRowSlopeAndFace2D)
{
  // The raster's southern row (y = 0, no tilt) is the deck profile's bed.
  const std::string file = writeRaster();
  Teuchos::ParameterList scene = terrainScene(2, "");
  auto& t = scene.sublist("Terrain");
  t.remove("Profile X");
  t.remove("Profile Z");
  t.set("File", file);
  t.set("Profile", std::string("Raster Row"));
  t.set("Profile Position", offsetY);
  t.set("Offset", numbers({offsetX, 0.0}));
  checkTerrainScene<2>(scene, out, success);
  std::remove(file.c_str());
}

TEUCHOS_UNIT_TEST(TerrainScene, RasterSlopeAndFace3D)
{
  const std::string file = writeRaster();
  checkTerrainScene<3>(terrainScene(3, file), out, success);
  std::remove(file.c_str());
}

TEUCHOS_UNIT_TEST(TerrainScene, InitialSurfaceRaster3D)
{
  const std::string bed = writeRaster(), surface = writeRaster(-1, true);
  Teuchos::ParameterList scene = terrainScene(3, bed);
  scene.sublist("Terrain").set("Initial Surface File", surface);
  checkTerrainScene<3>(scene, out, success, [](const Point<3>& x) { return stillWater + surfaceRise(x[0]); });
  std::remove(bed.c_str());
  std::remove(surface.c_str());
}

TEUCHOS_UNIT_TEST(TerrainScene, BuildingsOnTheRaster3D)
{
  const std::string bed = writeRaster();
  const std::string buildings =
      "terrain_scene_" + std::to_string(Teuchos::DefaultComm<int>::getComm()->getRank()) + "_buildings.geojson";
  std::ofstream(buildings) << buildingsGeoJson;
  Teuchos::ParameterList scene = terrainScene(3, bed);
  scene.sublist("Terrain").sublist("Buildings").set("File", buildings);
  scene.sublist("Terrain").sublist("Buildings").set("Roof Property", std::string("roof"));
  checkTerrainScene<3>(scene, out, success, nullptr, testRoofAt);
  // The layout tells the run log how many stand.
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const Kernel<3> kernel(KernelType::WendlandC2, 1.5 * dx);
  const SceneLayout<3> layout = sceneLayout<3>(*comm, testing::validatedScene(scene, 3), kernel);
  TEST_EQUALITY(layout.terrain->buildingFeatures(), 3);
  TEST_EQUALITY(layout.terrain->buildingsStanding(), 2);
  bool noted = false;
  for (const auto& note : layout.notes) noted = noted || has(note, "2 of the 3 buildings");
  TEST_ASSERT(noted);

  // A roof under the ground is refused, and so is a truncated file; buildings in 2D are.
  std::ofstream(buildings)
      << std::string(buildingsGeoJson).replace(std::string(buildingsGeoJson).find("0.03"), 4, "-0.4");
  const std::string buried = errorOf(3, scene);
  out << buried << "\n";
  TEST_ASSERT(has(buried, "'Nami/Scene/Terrain/Buildings/File'") && has(buried, "building 'ell'") &&
              has(buried, "not above its base"));
  std::ofstream(buildings) << "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\"";
  const std::string truncated = errorOf(3, scene);
  out << truncated << "\n";
  TEST_ASSERT(has(truncated, "'Nami/Scene/Terrain/Buildings/File'") && has(truncated, "not valid JSON"));
  Teuchos::ParameterList flat = terrainScene(2, "");
  flat.sublist("Terrain").sublist("Buildings").set("File", buildings);
  const std::string twoD = errorOf(2, flat);
  TEST_ASSERT(has(twoD, "'Nami/Scene/Terrain/Buildings/File'") && has(twoD, "3D only"));
  std::remove(bed.c_str());
  std::remove(buildings.c_str());
}

Teuchos::Array<std::string> strings(const std::vector<std::string>& v)
{
  return Teuchos::Array<std::string>(v.begin(), v.end());
}

// The box [lo, hi] (raster coordinates) as binary STL, or as ASCII STL.
std::string writeBoxStl(const std::string& name, const Point<3>& lo, const Point<3>& hi, bool binary)
{
  const std::string path =
      "terrain_scene_" + std::to_string(Teuchos::DefaultComm<int>::getComm()->getRank()) + "_" + name;
  const auto triangles = testing::boxTriangles(lo, hi);
  if (binary)
    testing::writeBinaryStl(path, triangles, "box");
  else
    testing::writeAsciiStl(path, triangles);
  return path;
}

// The footprint buildings of buildingsGeoJson as meshes: "slope" a box
// reaching below the bed, "ell" an L-shaped prism in OBJ, its top and bottom
// fans from the L's inner corner (from which the L is star-shaped).
std::vector<std::string> writeBuildingMeshes()
{
  const std::string rank = std::to_string(Teuchos::DefaultComm<int>::getComm()->getRank());
  const std::string slope =
      writeBoxStl("slope.stl", {1000.33, 2000.08, -0.5}, {1000.47, 2000.22, -0.3 + 0.175 + 0.0125 + 0.2}, true);
  const std::string ell = "terrain_scene_" + rank + "_ell.obj";
  std::ofstream obj(ell);
  const double corners[6][2] = {{1000.6, 2000.02},  {1000.78, 2000.02}, {1000.78, 2000.12},
                                {1000.68, 2000.12}, {1000.68, 2000.28}, {1000.6, 2000.28}};
  obj.precision(17);
  for (double z : {-0.6, 0.03})
    for (const auto& c : corners) obj << "v " << c[0] << " " << c[1] << " " << z << "\n";
  obj << "f 4 3 2 1 6 5\nf 10 11 12 7 8 9\n";  // bottom (seen from below) and top, from corner 4
  for (int k = 0; k < 6; ++k) {
    const int a = k + 1, b = (k + 1) % 6 + 1;
    obj << "f " << a << " " << b << " " << b + 6 << " " << a + 6 << "\n";
  }
  return {slope, ell};
}

// A deck under water over the flat bed: [0.58, 0.77] x [0.04, 0.26] x [-0.18, 0.03) (local).
bool deckAt(const Point<3>& x, int& which)
{
  which = x[0] >= 0.58 && x[0] <= 0.77 && x[1] >= 0.04 && x[1] <= 0.26 && x[2] >= -0.18 && x[2] < 0.03 ? 0 : -1;
  return which == 0;
}

TEUCHOS_UNIT_TEST(TerrainScene, StructuresAreTheBuildingsTheyMesh3D)
{
  // The same two buildings from footprints and from closed meshes give the
  // same particles, bit for bit, with the same tags.
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string bed = writeRaster();
  const std::string buildings = "terrain_scene_" + std::to_string(comm->getRank()) + "_buildings.geojson";
  std::ofstream(buildings) << buildingsGeoJson;
  Teuchos::ParameterList footprints = terrainScene(3, bed);
  footprints.sublist("Terrain").sublist("Buildings").set("File", buildings);
  footprints.sublist("Terrain").sublist("Buildings").set("Roof Property", std::string("roof"));
  const auto files = writeBuildingMeshes();
  Teuchos::ParameterList meshes = terrainScene(3, bed);
  meshes.sublist("Terrain").sublist("Structures").set("Files", strings(files));
  meshes.sublist("Terrain").sublist("Structures").set("Names", strings({"slope", "ell"}));
  checkTerrainScene<3>(meshes, out, success, nullptr, testRoofAt);

  const Kernel<3> kernel(KernelType::WendlandC2, 1.5 * dx);
  const auto a = testing::gatherScene(*buildScene<3>(comm, testing::validatedScene(footprints, 3), kernel));
  const auto fromMeshes = buildScene<3>(comm, testing::validatedScene(meshes, 3), kernel);
  const auto b = testing::gatherScene(*fromMeshes);
  TEST_EQUALITY(a.rows.size(), b.rows.size());
  int differ = 0;
  for (std::size_t k = 0; k < std::min(a.rows.size(), b.rows.size()); ++k)
    differ += a.rows[k].id != b.rows[k].id || a.rows[k].kind != b.rows[k].kind || a.rows[k].x != b.rows[k].x;
  TEST_EQUALITY_CONST(differ, 0);
  const SceneLayout<3> layout = sceneLayout<3>(*comm, testing::validatedScene(meshes, 3), kernel);
  TEST_EQUALITY(layout.terrain->structuresStanding(), 2);
  TEST_EQUALITY(layout.terrain->buildingIndices(), 2);
  TEST_ASSERT(layout.terrain->buildingIds() ==
              (std::vector<std::pair<long long, std::string>>{{0, "slope"}, {1, "ell"}}));
  // Without Names, a structure is named after its file.
  Teuchos::ParameterList unnamed = terrainScene(3, bed);
  unnamed.sublist("Terrain").sublist("Structures").set("Files", strings({"meshes/pier.v2.stl", "tank", "a,b.obj"}));
  const auto settings = terrainFromParameters<3>(testing::validatedScene(unnamed, 3).sublist("Terrain"));
  TEST_ASSERT(settings.structureNames == (std::vector<std::string>{"pier.v2", "tank", "a_b"}));
  bool noted = false;
  for (const auto& note : layout.notes) noted = noted || has(note, "2 of the 2 structures");
  TEST_ASSERT(noted);
  for (const auto& f : files) std::remove(f.c_str());
  std::remove(bed.c_str());
  std::remove(buildings.c_str());
}

TEUCHOS_UNIT_TEST(TerrainScene, DeckWithWaterUnderIt3D)
{
  // What no footprint can build: a solid with fluid under, around and over it.
  const std::string bed = writeRaster();
  const std::string deck = writeBoxStl("deck.stl", {1000.58, 2000.04, -0.18}, {1000.77, 2000.26, 0.03}, false);
  Teuchos::ParameterList scene = terrainScene(3, bed);
  scene.sublist("Terrain").sublist("Structures").set("Files", strings({deck}));
  scene.sublist("Terrain").sublist("Structures").set("Names", strings({"deck"}));
  checkTerrainScene<3>(scene, out, success, nullptr, nullptr, deckAt);
  // Fluid under the deck, solid nodes in it of both kinds, none deep inside... checked above; here its size.
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const Kernel<3> kernel(KernelType::WendlandC2, 1.5 * dx);
  const auto all = testing::gatherScene(*buildScene<3>(comm, testing::validatedScene(scene, 3), kernel));
  int under = 0, wall = 0, dummy = 0;
  for (const auto& row : all.rows) {
    int which = -1;
    const bool inDeck = deckAt(row.x, which);
    const auto kind = static_cast<ParticleKind>(static_cast<int>(row.kind));
    under += kind == ParticleKind::Fluid && row.x[0] > 0.58 && row.x[0] < 0.77 && row.x[1] > 0.04 && row.x[1] < 0.26 &&
             row.x[2] < -0.18;
    wall += inDeck && kind == ParticleKind::Wall;
    dummy += inDeck && kind == ParticleKind::Dummy;
  }
  out << under << " fluid under the deck, " << wall << " wall and " << dummy << " dummy in it\n";
  TEST_EQUALITY(under, 3 * 4);      // its 3 x 4 columns hold one fluid layer under it
  TEST_EQUALITY(dummy, 1 * 2 * 2);  // the inner column pairs' two middle levels
  TEST_EQUALITY(wall, 3 * 4 * 4 - dummy);

  // Bad meshes and names are refused naming the parameter.
  std::ofstream(deck) << "solid open\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                         "endloop\nendfacet\nendsolid open\n";
  const std::string open = errorOf(3, scene);
  out << open << "\n";
  TEST_ASSERT(has(open, "'Nami/Scene/Terrain/Structures/Files'") && has(open, "is not a closed surface"));
  scene.sublist("Terrain").sublist("Structures").set("Names", strings({"a", "b"}));
  TEST_ASSERT(has(errorOf(3, scene), "'Nami/Scene/Terrain/Structures/Names' has 2 names for 1 Files"));
  Teuchos::ParameterList flat = terrainScene(2, "");
  flat.sublist("Terrain").sublist("Structures").set("Files", strings({deck}));
  TEST_ASSERT(has(errorOf(2, flat), "'Nami/Scene/Terrain/Structures/Files'") && has(errorOf(2, flat), "3D only"));
  std::remove(deck.c_str());
  std::remove(bed.c_str());
}

TEUCHOS_UNIT_TEST(TerrainScene, BadInputNamesTheParameter)
{
  Teuchos::ParameterList decreasing = terrainScene(2, "");
  decreasing.sublist("Terrain").set("Profile X", numbers({0.0, 0.2, 0.2, 0.52, 0.8}));
  const std::string notIncreasing = errorOf(2, decreasing);
  out << notIncreasing << "\n";
  TEST_ASSERT(has(notIncreasing, "'Nami/Scene/Terrain/Profile X'") && has(notIncreasing, "strictly increasing"));

  Teuchos::ParameterList dry = terrainScene(2, "");
  dry.sublist("Terrain").set("Still Water Level", -0.4);
  dry.sublist("Terrain").set("Wall Top", 0.0);
  const std::string noWater = errorOf(2, dry);
  out << noWater << "\n";
  TEST_ASSERT(has(noWater, "'Nami/Scene/Terrain/Still Water Level' = -0.4") && has(noWater, "lowest bed lies at -0.3"));

  const std::string file = writeRaster(20);  // a NODATA column at x = 0.4
  const std::string nodata = errorOf(3, terrainScene(3, file));
  out << nodata << "\n";
  // The message names the lowest failing rank's own file.
  TEST_ASSERT(has(nodata, "'Nami/Scene/Terrain/File' = 'terrain_scene_") &&
              has(nodata, "NODATA at the node (1000.4, "));
  Teuchos::ParameterList cropped = terrainScene(3, file);
  cropped.sublist("Terrain").set("Crop Lower", numbers({1000.0, 2000.0}));
  cropped.sublist("Terrain").set("Crop Upper", numbers({1000.3, 2000.3}));  // x < 0.3: clear of the NODATA
  TEST_EQUALITY(errorOf(3, cropped), "");
  cropped.sublist("Terrain").set("Crop Upper", numbers({1000.3, 2000.5}));
  const std::string outside = errorOf(3, cropped);
  out << outside << "\n";
  TEST_ASSERT(has(outside, "'Nami/Scene/Terrain/Crop Lower'") && has(outside, "reach outside the raster"));
  std::remove(file.c_str());

  const std::string missing = errorOf(3, terrainScene(3, "no_such_bed.asc"));
  TEST_ASSERT(has(missing, "'Nami/Scene/Terrain/File' = 'no_such_bed.asc'") && has(missing, "cannot open"));
}
