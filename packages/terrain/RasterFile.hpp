#pragma once
// A raster file in one of the formats Nami reads: ESRI ASCII grid, regular
// XYZ text, or (built with NAMI_WITH_GDAL) anything GDAL reads. Opening reads
// the grid's geometry only; read() returns one window of it.
#include <string>

#include "terrain/RasterGrid.hpp"

namespace nami {

enum class RasterFormat { EsriAscii, Xyz, Gdal };

/// Accepted names: "Auto" (by extension: .asc ESRI ASCII; .xyz, .txt, .csv,
/// .dat XYZ; anything else GDAL), "ESRI ASCII", "XYZ", "GDAL".
RasterFormat rasterFormatFor(const std::string& path, const std::string& name);

/// Whether this build reads GDAL rasters.
bool gdalAvailable();

class RasterFile {
 public:
  /// Throws RasterError as the format's reader does, and for GDAL in a build without it.
  RasterFile(const std::string& path, RasterFormat format);

  const std::string& path() const { return path_; }
  RasterFormat format() const { return format_; }
  const RasterGeometry& geometry() const { return geometry_; }
  /// The values of a window of the geometry.
  RasterWindow read(const IndexWindow& window) const;

 private:
  std::string path_;
  RasterFormat format_;
  RasterGeometry geometry_;
};

}  // namespace nami
