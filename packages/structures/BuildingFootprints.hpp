#pragma once
// Building footprints for a terrain scene: polygons (holes and several parts
// allowed) with a height above their base or a roof elevation, read from a
// GeoJSON FeatureCollection (RFC 7946; always built in) or, with
// NAMI_WITH_GDAL, from any vector format GDAL's OGR reads (Shapefile,
// GeoPackage, ...). Coordinates are the file's own (the raster's projected
// coordinates); a third coordinate is ignored.
//
// The GeoJSON reader parses the file feature by feature and keeps only the
// footprints the caller asks for, so a rank holds the buildings near its
// part of the scene, never a whole city's file in memory.
#include <array>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nami {

/// A footprint file that cannot be read: missing, malformed (the message names
/// the byte or the feature), or holding a feature that is not a building.
class FootprintError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using PlanePoint = std::array<double, 2>;

struct Footprint {
  std::size_t index = 0;  ///< position among the file's features (0-based): the building's number
  std::string
      id;  ///< the feature's id (GeoJSON "id", OGR FID), or "feature <index>"; commas and line breaks become '_'
  /// Every ring of every part, exterior and holes alike, each closed
  /// implicitly (a repeated first point is dropped). Inside is the even-odd rule
  /// over all of them.
  std::vector<std::vector<PlanePoint>> rings;
  double height = 0.0;  ///< above the base; used when hasRoof is false
  bool hasRoof = false;
  double roof = 0.0;  ///< roof elevation, the file's vertical units
  PlanePoint lower{}, upper{};

  bool contains(const PlanePoint& p) const;
};

struct FootprintOptions {
  std::string format = "Auto";  ///< "Auto" (by extension: .geojson, .json GeoJSON; else OGR), "GeoJSON", "OGR"
  std::string heightProperty = "height";
  std::string roofProperty;    ///< empty: roofs come from heights only
  double defaultHeight = 0.0;  ///< for a feature without either; 0: such a feature is an error
};

struct FootprintFile {
  std::vector<Footprint> kept;  ///< in file order
  std::size_t features = 0;     ///< all building features in the file
};

/// Reads `path`, keeping the footprints for which keep() is true (all when
/// keep is empty). Throws FootprintError for a file that cannot be opened or
/// parsed, a feature whose geometry is not a Polygon or MultiPolygon, a ring
/// of fewer than 3 points, and a missing, non-numeric or non-positive height.
FootprintFile readFootprints(const std::string& path, const FootprintOptions& options,
                             const std::function<bool(const Footprint&)>& keep = {});

/// True when the formats OGR reads are built in.
bool footprintsThroughOgr();

}  // namespace nami
