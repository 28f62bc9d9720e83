#include "structures/BuildingFootprints.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "structures/detail/FootprintAssembly.hpp"
#include "structures/detail/NumberText.hpp"

namespace nami {

using detail::PropertyValue;

bool Footprint::contains(const PlanePoint& p) const
{
  if (p[0] < lower[0] || p[0] > upper[0] || p[1] < lower[1] || p[1] > upper[1]) return false;
  bool inside = false;  // even-odd: a ray towards +x crosses the boundary an odd number of times
  for (const auto& ring : rings)
    for (std::size_t a = 0, b = ring.size() - 1; a < ring.size(); b = a++) {
      const PlanePoint &u = ring[a], &v = ring[b];
      if ((u[1] > p[1]) != (v[1] > p[1]) && p[0] < u[0] + (p[1] - u[1]) * (v[0] - u[0]) / (v[1] - u[1]))
        inside = !inside;
    }
  return inside;
}

namespace detail {

namespace {
double valueOf(const PropertyValue& v, const std::string& property, const std::string& where)
{
  if (v.numeric) return v.number;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v.text.c_str(), &end);
  if (end == v.text.c_str() || *end != '\0' || errno != 0 || !std::isfinite(x))
    throw FootprintError(where + ": property '" + property + "' = '" + v.text + "' is not a number");
  return x;
}
}  // namespace

Footprint assembleFootprint(std::size_t index, std::string id, std::vector<std::vector<PlanePoint>> rings,
                            const PropertyValue& height, const PropertyValue& roof, const FootprintOptions& options,
                            const std::string& where)
{
  Footprint f;
  f.index = index;
  f.id = id.empty() ? "feature " + std::to_string(index) : std::move(id);
  for (char& c : f.id)  // ids name CSV columns and log lines
    if (c == ',' || c == '\n' || c == '\r') c = '_';
  f.lower = {HUGE_VAL, HUGE_VAL};
  f.upper = {-HUGE_VAL, -HUGE_VAL};
  for (auto& ring : rings) {
    if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    if (ring.size() < 3)
      throw FootprintError(where + ": a ring of " + std::to_string(ring.size()) +
                           " distinct points; accepted: rings of at least 3");
    for (const auto& p : ring)
      for (int a = 0; a < 2; ++a) {
        if (!std::isfinite(p[a])) throw FootprintError(where + ": a coordinate that is not a finite number");
        f.lower[a] = std::min(f.lower[a], p[a]);
        f.upper[a] = std::max(f.upper[a], p[a]);
      }
  }
  if (rings.empty()) throw FootprintError(where + ": a polygon without rings");
  f.rings = std::move(rings);
  if (!options.roofProperty.empty() && roof.present) {
    f.hasRoof = true;
    f.roof = valueOf(roof, options.roofProperty, where);
    return f;
  }
  if (height.present) {
    f.height = valueOf(height, options.heightProperty, where);
  } else if (options.defaultHeight > 0.0) {
    f.height = options.defaultHeight;
  } else {
    throw FootprintError(where + ": no property '" + options.heightProperty + "'" +
                         (options.roofProperty.empty() ? "" : " nor '" + options.roofProperty + "'") +
                         "; accepted: every building with a height, or a Default Height above 0");
  }
  if (!(f.height > 0.0))
    throw FootprintError(where + ": property '" + options.heightProperty + "' = " + numberText(f.height) +
                         "; accepted: a height above 0");
  return f;
}

#ifndef NAMI_WITH_GDAL
FootprintFile readOgrFootprints(const std::string& path, const FootprintOptions&,
                                const std::function<bool(const Footprint&)>&)
{
  throw FootprintError("'" + path + "': this build reads GeoJSON only (Nami was built without GDAL); " +
                       "accepted: a .geojson file, or a build with NAMI_WITH_GDAL for Shapefile, GeoPackage, ...");
}
#endif

}  // namespace detail

namespace {
using Json = nlohmann::json;

PropertyValue propertyOf(const Json& properties, const std::string& name)
{
  PropertyValue v;
  if (name.empty() || !properties.is_object()) return v;
  const auto it = properties.find(name);
  if (it == properties.end() || it->is_null()) return v;
  v.present = true;
  if (it->is_number()) {
    v.numeric = true;
    v.number = it->get<double>();
  } else {
    v.text = it->is_string() ? it->get<std::string>() : it->dump();
  }
  return v;
}

std::vector<PlanePoint> ringOf(const Json& ring, const std::string& where)
{
  if (!ring.is_array()) throw FootprintError(where + ": a ring that is not an array of positions");
  std::vector<PlanePoint> points;
  points.reserve(ring.size());
  for (const Json& p : ring) {
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      throw FootprintError(where + ": a position that is not [x, y] or [x, y, z]");
    points.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return points;
}

void appendPolygon(const Json& polygon, std::vector<std::vector<PlanePoint>>& rings, const std::string& where)
{
  if (!polygon.is_array()) throw FootprintError(where + ": polygon coordinates that are not an array of rings");
  for (const Json& ring : polygon) rings.push_back(ringOf(ring, where));
}

// One feature of the collection: its footprint, checked.
Footprint footprintOf(const Json& feature, std::size_t index, const FootprintOptions& options, const std::string& path)
{
  std::string id;
  if (feature.is_object()) {
    const auto it = feature.find("id");
    if (it != feature.end()) id = it->is_string() ? it->get<std::string>() : it->dump();
  }
  const std::string where =
      "'" + path + "': feature " + std::to_string(index) + (id.empty() ? "" : " (id '" + id + "')");
  if (!feature.is_object() || feature.value("type", Json()) != "Feature")
    throw FootprintError(where + " is not a GeoJSON Feature object");
  const Json& geometry = feature.value("geometry", Json());
  if (!geometry.is_object()) throw FootprintError(where + " has no geometry; accepted: a Polygon or MultiPolygon");
  const std::string type = geometry.value("type", std::string());
  const Json& coordinates = geometry.value("coordinates", Json());
  std::vector<std::vector<PlanePoint>> rings;
  if (type == "Polygon") {
    appendPolygon(coordinates, rings, where);
  } else if (type == "MultiPolygon" && coordinates.is_array()) {
    for (const Json& polygon : coordinates) appendPolygon(polygon, rings, where);
  } else {
    throw FootprintError(where + ": geometry '" + type + "'; accepted: Polygon or MultiPolygon");
  }
  const Json& properties = feature.value("properties", Json());
  return detail::assembleFootprint(index, id, std::move(rings), propertyOf(properties, options.heightProperty),
                                   propertyOf(properties, options.roofProperty), options, where);
}

bool endsWith(const std::string& s, const std::string& tail)
{
  if (s.size() < tail.size()) return false;
  for (std::size_t k = 0; k < tail.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - tail.size() + k])) != tail[k]) return false;
  return true;
}

FootprintFile readGeoJson(const std::string& path, const FootprintOptions& options,
                          const std::function<bool(const Footprint&)>& keep)
{
  std::ifstream in(path);
  if (!in) throw FootprintError("cannot open '" + path + "'");
  FootprintFile file;
  std::string topKey;
  bool sawFeatures = false;
  // Each feature is handed over as soon as it is parsed and then discarded,
  // so that memory holds one feature at a time. Depth 1 is the collection's
  // members, depth 2 the features in its "features" array.
  Json::parser_callback_t onValue = [&](int depth, Json::parse_event_t event, Json& parsed) {
    if (depth == 1 && event == Json::parse_event_t::key) topKey = parsed.get<std::string>();
    if (depth == 1 && event == Json::parse_event_t::array_start && topKey == "features") sawFeatures = true;
    if (depth == 2 && topKey == "features" && event == Json::parse_event_t::object_end) {
      Footprint f = footprintOf(parsed, file.features++, options, path);
      if (!keep || keep(f)) file.kept.push_back(std::move(f));
      return false;
    }
    return true;
  };
  Json top;
  try {
    top = Json::parse(in, onValue);
  } catch (const Json::parse_error& e) {
    throw FootprintError("'" + path + "' is not valid JSON: " + e.what());
  }
  if (!top.is_object() || top.value("type", Json()) != "FeatureCollection" || !sawFeatures)
    throw FootprintError("'" + path +
                         "' is not a GeoJSON FeatureCollection; accepted: {\"type\": \"FeatureCollection\", "
                         "\"features\": [...]} of Polygon or MultiPolygon features");
  return file;
}
}  // namespace

bool footprintsThroughOgr()
{
#ifdef NAMI_WITH_GDAL
  return true;
#else
  return false;
#endif
}

FootprintFile readFootprints(const std::string& path, const FootprintOptions& options,
                             const std::function<bool(const Footprint&)>& keep)
{
  const bool geoJson = options.format == "GeoJSON" ||
                       (options.format == "Auto" && (endsWith(path, ".geojson") || endsWith(path, ".json")));
  return geoJson ? readGeoJson(path, options, keep) : detail::readOgrFootprints(path, options, keep);
}

}  // namespace nami
