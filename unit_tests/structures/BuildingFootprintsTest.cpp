// Building footprints from GeoJSON (and, built with GDAL, the same file
// through OGR): rings, holes and parts as the file gives them, the even-odd
// inside test against the shapes drawn here, heights from numbers and
// numeric text, a roof property that wins over the height, the default
// height, ids, and the caller's filter (every feature counted, only the
// kept ones held). Bad files are refused with the feature named. Each rank
// reads its own copy.
#include <cstdio>
#include <fstream>
#include <string>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "structures/BuildingFootprints.hpp"

namespace {
using namespace nami;

std::string writeFile(const std::string& name, const std::string& text)
{
  const std::string path = "footprints_" + std::to_string(Teuchos::DefaultComm<int>::getComm()->getRank()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

// 0: a 10 x 10 square at the origin with a 4 x 4 courtyard in its middle;
// 1: an L (the square [20, 30] x [0, 10] less its quarter [25, 30] x [5, 10]),
//    height as text, a roof elevation too;
// 2: two parts, [40, 42] x [0, 2] and [44, 46] x [0, 2], no height;
// 3: a triangle with a 3D position and a repeated closing point.
const char* town = R"({"type": "FeatureCollection",
 "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32654", "height": "not a feature"}},
 "features": [
  {"type": "Feature", "id": "courtyard", "properties": {"height": 12.5},
   "geometry": {"type": "Polygon", "coordinates": [
     [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]],
     [[3, 3], [7, 3], [7, 7], [3, 7], [3, 3]]]}},
  {"type": "Feature", "id": 17, "properties": {"height": "8", "roof": 31.5},
   "geometry": {"type": "Polygon", "coordinates": [[[20, 0], [30, 0], [30, 5], [25, 5], [25, 10], [20, 10]]]}},
  {"type": "Feature", "properties": {"name": "twins"},
   "geometry": {"type": "MultiPolygon", "coordinates": [
     [[[40, 0], [42, 0], [42, 2], [40, 2]]],
     [[[44, 0], [46, 0], [46, 2], [44, 2]]]]}},
  {"type": "Feature", "properties": {"height": 3},
   "geometry": {"type": "Polygon", "coordinates": [[[50, 0, 1.5], [54, 0, 1.5], [50, 4, 1.5], [50, 0, 1.5]]]}}
 ]})";

void checkTown(const FootprintFile& file, bool viaOgr, Teuchos::FancyOStream& out, bool& success)
{
  TEST_EQUALITY(file.features, 4u);
  TEST_EQUALITY(file.kept.size(), 4u);
  if (file.kept.size() != 4u) return;
  const Footprint &square = file.kept[0], &ell = file.kept[1], &twins = file.kept[2], &triangle = file.kept[3];
  for (std::size_t k = 0; k < 4; ++k) TEST_EQUALITY(file.kept[k].index, k);
  if (!viaOgr) {  // OGR gives FIDs
    TEST_EQUALITY(square.id, "courtyard");
    TEST_EQUALITY(ell.id, "17");
    TEST_EQUALITY(twins.id, "feature 2");
  }
  TEST_EQUALITY(square.rings.size(), 2u);
  TEST_EQUALITY(square.rings[0].size(), 4u);  // the closing point dropped
  TEST_EQUALITY(twins.rings.size(), 2u);
  TEST_EQUALITY(triangle.rings[0].size(), 3u);
  TEST_FLOATING_EQUALITY(square.height, 12.5, 1e-15);
  TEST_ASSERT(!square.hasRoof);
  TEST_ASSERT(ell.hasRoof);
  TEST_FLOATING_EQUALITY(ell.roof, 31.5, 1e-15);
  TEST_FLOATING_EQUALITY(twins.height, 6.0, 1e-15);  // the default
  TEST_FLOATING_EQUALITY(triangle.height, 3.0, 1e-15);
  TEST_EQUALITY(square.lower[0], 0.0);
  TEST_EQUALITY(square.upper[1], 10.0);
  TEST_EQUALITY(twins.lower[0], 40.0);
  TEST_EQUALITY(twins.upper[0], 46.0);

  // Inside, against the shapes as drawn.
  int wrong = 0, tried = 0;
  for (double x = -0.75; x < 56; x += 0.5)
    for (double y = -0.75; y < 11; y += 0.5) {
      const PlanePoint p{x, y};
      const bool inSquare = x > 0 && x < 10 && y > 0 && y < 10 && !(x > 3 && x < 7 && y > 3 && y < 7);
      const bool inEll = x > 20 && x < 30 && y > 0 && y < 10 && !(x > 25 && y > 5);
      const bool inTwins = y > 0 && y < 2 && ((x > 40 && x < 42) || (x > 44 && x < 46));
      const bool inTriangle = x > 50 && y > 0 && x + y < 54;
      wrong += square.contains(p) != inSquare;
      wrong += ell.contains(p) != inEll;
      wrong += twins.contains(p) != inTwins;
      wrong += triangle.contains(p) != inTriangle;
      tried += 4;
    }
  out << tried << " points tried, " << wrong << " wrong\n";
  TEST_EQUALITY_CONST(wrong, 0);
}

FootprintOptions townOptions(const std::string& format)
{
  FootprintOptions o;
  o.format = format;
  o.roofProperty = "roof";
  o.defaultHeight = 6.0;
  return o;
}

std::string errorOf(const std::string& text, FootprintOptions options = townOptions("GeoJSON"))
{
  const std::string path = writeFile("bad.geojson", text);
  std::string message;
  try {
    readFootprints(path, options);
  } catch (const FootprintError& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

bool has(const std::string& message, const std::string& part)
{
  return message.find(part) != std::string::npos;
}

std::string oneFeature(const std::string& geometry, const std::string& properties)
{
  return R"({"type": "FeatureCollection", "features": [{"type": "Feature", "id": "b1", "properties": )" + properties +
         R"(, "geometry": )" + geometry + "}]}";
}
const std::string square = R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 1]]]})";
}  // namespace

TEUCHOS_UNIT_TEST(BuildingFootprints, GeoJsonRingsHolesPartsAndHeights)
{
  const std::string path = writeFile("town.geojson", town);
  checkTown(readFootprints(path, townOptions("Auto")), false, out, success);
  std::remove(path.c_str());
}

TEUCHOS_UNIT_TEST(BuildingFootprints, KeepsWhatTheCallerAsksForAndCountsEverything)
{
  const std::string path = writeFile("town.geojson", town);
  const FootprintFile file =
      readFootprints(path, townOptions("GeoJSON"), [](const Footprint& f) { return f.lower[0] >= 20.0; });
  TEST_EQUALITY(file.features, 4u);
  TEST_EQUALITY(file.kept.size(), 3u);
  if (file.kept.size() == 3u) TEST_EQUALITY(file.kept[0].index, 1u);
  std::remove(path.c_str());
}

#ifdef NAMI_TEST_READS_THROUGH_OGR
TEUCHOS_UNIT_TEST(BuildingFootprints, TheSameThroughOgr)
{
  const std::string path = writeFile("town_ogr.geojson", town);
  checkTown(readFootprints(path, townOptions("OGR")), true, out, success);
  std::remove(path.c_str());
  std::string missing;
  try {
    readFootprints("no_such_town.shp", townOptions("Auto"));
  } catch (const FootprintError& e) {
    missing = e.what();
  }
  TEST_ASSERT(has(missing, "GDAL cannot open 'no_such_town.shp'"));
}
#endif

TEUCHOS_UNIT_TEST(BuildingFootprints, BadFilesNameTheFeature)
{
  std::string e;
  try {
    readFootprints("no_such_town.geojson", townOptions("Auto"));
  } catch (const FootprintError& error) {
    e = error.what();
  }
  TEST_ASSERT(has(e, "cannot open 'no_such_town.geojson'"));

  e = errorOf(R"({"type": "FeatureCollection", "features": [{"type": "Feature", )");
  out << e << "\n";
  TEST_ASSERT(has(e, "is not valid JSON") && has(e, "line 1, column 64"));

  e = errorOf(R"({"type": "Feature", "geometry": null})");
  TEST_ASSERT(has(e, "is not a GeoJSON FeatureCollection"));

  e = errorOf(oneFeature(R"({"type": "LineString", "coordinates": [[0, 0], [1, 1]]})", R"({"height": 3})"));
  out << e << "\n";
  TEST_ASSERT(has(e, "feature 0 (id 'b1')") && has(e, "geometry 'LineString'") && has(e, "Polygon or MultiPolygon"));

  e = errorOf(oneFeature(square, R"({"storeys": 3})"), FootprintOptions{});
  out << e << "\n";
  TEST_ASSERT(has(e, "feature 0 (id 'b1')") && has(e, "no property 'height'") && has(e, "Default Height"));

  e = errorOf(oneFeature(square, R"({"height": "tall"})"));
  TEST_ASSERT(has(e, "property 'height' = 'tall' is not a number"));

  e = errorOf(oneFeature(square, R"({"height": -2})"));
  TEST_ASSERT(has(e, "property 'height' = -2; accepted: a height above 0"));

  e = errorOf(oneFeature(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 0]]]})", R"({"height": 3})"));
  TEST_ASSERT(has(e, "a ring of 2 distinct points"));
}
