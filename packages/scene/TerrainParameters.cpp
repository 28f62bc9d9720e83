#include "scene/TerrainParameters.hpp"

#include <limits>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "input/ValueText.hpp"
#include "structures/TriangleMesh.hpp"

namespace nami {

namespace {
const std::string path = "Nami/Scene/Terrain/";

std::vector<double> numbersOf(const Teuchos::ParameterList& list, const std::string& name)
{
  const auto a = list.get<Teuchos::Array<double>>(name);
  return std::vector<double>(a.begin(), a.end());
}

void requireLength(const std::vector<double>& v, const std::string& name, std::size_t n, const std::string& what)
{
  if (!v.empty() && v.size() != n)
    throw InputError("parameter '" + path + name + "' has " + std::to_string(v.size()) +
                     " numbers; accepted: none or " + std::to_string(n) + " (" + what + ")");
}
}  // namespace

void declareTerrainParameters(Teuchos::ParameterList& scene, int dim)
{
  const double big = std::numeric_limits<double>::max();
  auto& t = addSublist(scene, "Terrain",
                       "A bed from an elevation raster or a deck profile, still water above it, wall and dummy "
                       "particles below it (Type = Terrain; the last axis is up; doc/theory.md, Terrain walls)");
  addString(t, "File", "",
            "Elevation raster (ESRI ASCII .asc, regular XYZ text, or any GDAL raster); empty with Profile = Deck");
  addEnum(t, "Format", "Auto", {"Auto", "ESRI ASCII", "XYZ", "GDAL"},
          "Format of File; Auto: by extension (.asc ESRI ASCII; .xyz, .txt, .csv, .dat XYZ; else GDAL)");
  addBool(t, "Depth Positive Down", false,
          "Whether the values are depths below still water (positive down), as the NTHMP Monai file stores them");
  addNumber(t, "Vertical Scale", 1.0, 1e-12, 1e12, "Factor on the values (after the sign of Depth Positive Down)");
  addPointList(t, "Crop Lower", Teuchos::Array<double>(), dim - 1,
               "Lower corner of the footprint, horizontal raster coordinates (Dimension - 1 numbers; along the "
               "profile in 2D); empty = the whole raster or profile");
  addPointList(t, "Crop Upper", Teuchos::Array<double>(), dim - 1, "Upper corner of the footprint (as Crop Lower)");
  addPointList(t, "Offset", Teuchos::Array<double>(), dim,
               "Subtracted from raster coordinates (Dimension numbers, the last one from the scaled elevation): "
               "the raster point that becomes the scene's origin; empty = none");
  addNumber(t, "Still Water Level", 0.0, -big, big, "Elevation of the still water surface (m, local)");
  addString(t, "Initial Surface File", "",
            "Raster of the initial surface elevation above the Still Water Level (same Format; values times Vertical "
            "Scale, never the sign of Depth Positive Down), on the bed's horizontal coordinates; it must cover the "
            "footprint; empty = still water. Not with Profile = Deck. Initial Pressure = Hydrostatic still measures "
            "depth from the highest fluid particle");
  addEnum(t, "Profile", "Deck", {"Deck", "Raster Row", "Raster Column"},
          "2D only: the bed along Profile X / Profile Z (Deck), or along one raster row (constant y) or column "
          "(constant x) of File");
  addNumber(t, "Profile Position", 0.0, -big, big,
            "2D raster profile: raster y of the row or x of the column (interpolated between raster lines)");
  addPointList(t, "Profile X", Teuchos::Array<double>(), 1,
               "2D deck profile: strictly increasing horizontal positions of the bed's vertices (raster units)");
  addPointList(t, "Profile Z", Teuchos::Array<double>(), 1,
               "2D deck profile: bed elevation at each Profile X (raster units, as File's values)");
  addInteger(t, "Wall Layers", 0, 0, 20,
             "Thickness of the solid under the bed in particle spacings, measured as distance from the nearest "
             "lattice node above the bed; 0 = as many as fill the kernel support");
  addBool(t, "Side Walls", false,
          "Close the footprint with vertical walls (Wall Layers thick) on every side, up to Wall Top");
  addNumber(t, "Wall Top", 0.0, -big, big, "Elevation of the side walls' top (m, local); above Still Water Level");
  auto& b = addSublist(t, "Buildings",
                       "3D only: buildings extruded from footprint polygons, standing on the bed with a flat roof; "
                       "their faces and roofs are walls with dummy layers inside (doc/theory.md, Buildings)");
  addString(b, "File", "",
            "Footprints: a GeoJSON FeatureCollection of Polygon / MultiPolygon features, or (built with GDAL) any "
            "vector file OGR reads, in the raster's horizontal coordinates (Offset is subtracted); empty = none");
  addEnum(b, "Format", "Auto", {"Auto", "GeoJSON", "OGR"},
          "Format of File; Auto: .geojson and .json are GeoJSON, anything else goes through OGR");
  addString(b, "Height Property", "height",
            "Property holding a building's height above its base, the lowest bed under it (raster vertical units, "
            "times Vertical Scale)");
  addString(b, "Roof Property", "",
            "Property holding a roof elevation instead (local = Vertical Scale x value - Offset's last number); it "
            "wins over the height where a feature has both; empty = heights only");
  addNumber(b, "Default Height", 0.0, 0.0, big,
            "Height of a building with neither property (raster vertical units); 0 = every building needs one");
  auto& m = addSublist(t, "Structures",
                       "3D only: solids of any shape from closed triangle meshes (STL, binary or ASCII, and OBJ); "
                       "their surfaces are walls with dummy layers inside (doc/theory.md, Structures)");
  m.set("Files", Teuchos::Array<std::string>(),
        "One closed triangle mesh per structure, in the raster's horizontal coordinates (Offset is subtracted) "
        "and elevations (local = Vertical Scale x z - Offset's last number)");
  m.set("Names", Teuchos::Array<std::string>(),
        "One name per file for the forces and the log; empty = the files' names without folder and extension");
  addEnum(m, "Format", "Auto", {meshFormats.begin(), meshFormats.end()},
          "Format of the Files; Auto: .stl is STL (binary or ASCII, told by the size), .obj is OBJ");
}

template <int Dim>
TerrainSettings<Dim> terrainFromParameters(const Teuchos::ParameterList& t)
{
  TerrainSettings<Dim> s;
  s.file = t.get<std::string>("File");
  s.surfaceFile = t.get<std::string>("Initial Surface File");
  s.format = t.get<std::string>("Format");
  s.verticalFactor = (t.get<bool>("Depth Positive Down") ? -1.0 : 1.0) * t.get<double>("Vertical Scale");
  const auto lo = numbersOf(t, "Crop Lower"), hi = numbersOf(t, "Crop Upper"), off = numbersOf(t, "Offset");
  requireLength(lo, "Crop Lower", Dim - 1, "horizontal raster coordinates");
  requireLength(hi, "Crop Upper", Dim - 1, "horizontal raster coordinates");
  requireLength(off, "Offset", Dim, "horizontal raster coordinates, then elevation");
  if (lo.empty() != hi.empty())
    throw InputError("parameters '" + path + "Crop Lower' and '" + path +
                     "Crop Upper': one is given, the other not; accepted: both or neither");
  s.hasCrop = !lo.empty();
  for (int a = 0; a + 1 < Dim && s.hasCrop; ++a) {
    s.cropLower[a] = lo[a];
    s.cropUpper[a] = hi[a];
    if (!(hi[a] > lo[a]))
      throw InputError("parameter '" + path + "Crop Upper' = " + numberText(hi[a]) + " on axis " + std::to_string(a) +
                       " is not above 'Crop Lower' = " + numberText(lo[a]) + "; accepted: Upper > Lower on every axis");
  }
  for (int a = 0; a < Dim && !off.empty(); ++a) s.offset[a] = off[a];
  s.stillWaterLevel = t.get<double>("Still Water Level");
  const std::string profile = t.get<std::string>("Profile");
  s.profile = profile == "Deck"         ? ProfileSource::Deck
              : profile == "Raster Row" ? ProfileSource::RasterRow
                                        : ProfileSource::RasterColumn;
  if (Dim == 3) s.profile = ProfileSource::RasterRow;  // 3D: the raster itself is the bed, no profile
  s.profilePosition = t.get<double>("Profile Position");
  s.profileX = numbersOf(t, "Profile X");
  s.profileZ = numbersOf(t, "Profile Z");
  s.wallLayers = t.get<int>("Wall Layers");
  s.sideWalls = t.get<bool>("Side Walls");
  s.wallTop = t.get<double>("Wall Top");
  const auto& b = t.sublist("Buildings");
  s.buildingsFile = b.get<std::string>("File");
  s.buildings.format = b.get<std::string>("Format");
  s.buildings.heightProperty = b.get<std::string>("Height Property");
  s.buildings.roofProperty = b.get<std::string>("Roof Property");
  s.buildings.defaultHeight = b.get<double>("Default Height");
  if (Dim == 2 && !s.buildingsFile.empty())
    throw InputError("parameter '" + path + "Buildings/File' = '" + s.buildingsFile +
                     "' in a 2D scene; accepted: buildings in 3D only (Dimension = 3), or no File");
  if (!s.buildingsFile.empty() && s.buildings.format == "OGR" && !footprintsThroughOgr())
    throw InputError("parameter '" + path + "Buildings/Format' = 'OGR', but this Nami was built without GDAL; " +
                     "accepted: GeoJSON, or a build with NAMI_WITH_GDAL");
  const auto& m = t.sublist("Structures");
  for (const auto& f : m.get<Teuchos::Array<std::string>>("Files")) s.structureFiles.push_back(f);
  for (const auto& n : m.get<Teuchos::Array<std::string>>("Names")) s.structureNames.push_back(n);
  s.structureFormat = m.get<std::string>("Format");
  if (Dim == 2 && !s.structureFiles.empty())
    throw InputError("parameter '" + path + "Structures/Files' names " + std::to_string(s.structureFiles.size()) +
                     " meshes in a 2D scene; accepted: structures in 3D only (Dimension = 3), or no Files");
  if (!s.structureNames.empty() && s.structureNames.size() != s.structureFiles.size())
    throw InputError("parameter '" + path + "Structures/Names' has " + std::to_string(s.structureNames.size()) +
                     " names for " + std::to_string(s.structureFiles.size()) +
                     " Files; accepted: one name per file, or none");
  for (std::size_t k = 0; k < s.structureFiles.size(); ++k) {
    if (s.structureFiles[k].empty())
      throw InputError("parameter '" + path + "Structures/Files': entry " + std::to_string(k) +
                       " is empty; accepted: the path of an STL or OBJ file");
    if (s.structureNames.size() <= k) {  // the file's name without folder and extension
      std::string name = s.structureFiles[k].substr(s.structureFiles[k].find_last_of('/') + 1);
      const auto dot = name.find_last_of('.');
      if (dot != std::string::npos && dot > 0) name.resize(dot);
      s.structureNames.push_back(name);
    }
    for (char& c : s.structureNames[k])  // names head CSV columns and log lines
      if (c == ',' || c == '\n' || c == '\r') c = '_';
  }
  const bool deckProfile = Dim == 2 && s.profile == ProfileSource::Deck;
  if (deckProfile) {
    if (s.profileX.size() < 2)
      throw InputError("parameter '" + path + "Profile X' has " + std::to_string(s.profileX.size()) +
                       " numbers; accepted with Profile = Deck: at least 2, strictly increasing");
    if (s.profileZ.size() != s.profileX.size())
      throw InputError("parameter '" + path + "Profile Z' has " + std::to_string(s.profileZ.size()) +
                       " numbers; accepted: as many as Profile X (" + std::to_string(s.profileX.size()) + ")");
    for (std::size_t k = 1; k < s.profileX.size(); ++k)
      if (!(s.profileX[k] > s.profileX[k - 1]))
        throw InputError("parameter '" + path + "Profile X': entry " + std::to_string(k) + " (" +
                         numberText(s.profileX[k]) + ") does not exceed entry " + std::to_string(k - 1) + " (" +
                         numberText(s.profileX[k - 1]) + "); accepted: strictly increasing positions");
  } else if (s.file.empty()) {
    throw InputError("parameter '" + path + "File' is empty; accepted: the path of an elevation raster" +
                     std::string(Dim == 2 ? " (or Profile = Deck with Profile X and Profile Z)" : ""));
  }
  if (deckProfile && !s.surfaceFile.empty())
    throw InputError("parameter '" + path + "Initial Surface File' = '" + s.surfaceFile +
                     "' with Profile = Deck; accepted: a surface raster with a raster bed (File, Profile = Raster "
                     "Row or Raster Column in 2D), or none");
  if (s.sideWalls && !(s.wallTop > s.stillWaterLevel))
    throw InputError("parameter '" + path + "Wall Top' = " + numberText(s.wallTop) +
                     " is not above 'Still Water Level' = " + numberText(s.stillWaterLevel) +
                     "; accepted with Side Walls = true: a Wall Top above the water");
  return s;
}

template TerrainSettings<2> terrainFromParameters<2>(const Teuchos::ParameterList&);
template TerrainSettings<3> terrainFromParameters<3>(const Teuchos::ParameterList&);

}  // namespace nami
