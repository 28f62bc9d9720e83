#include "terrain/RasterFile.hpp"

#include <algorithm>
#include <cctype>

#include "terrain/EsriAsciiGrid.hpp"
#include "terrain/RasterError.hpp"
#include "terrain/XyzGrid.hpp"
#ifdef NAMI_WITH_GDAL
#include "terrain/GdalRaster.hpp"
#endif

namespace nami {

RasterFormat rasterFormatFor(const std::string& path, const std::string& name)
{
  if (name == "ESRI ASCII") return RasterFormat::EsriAscii;
  if (name == "XYZ") return RasterFormat::Xyz;
  if (name == "GDAL") return RasterFormat::Gdal;
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "asc") return RasterFormat::EsriAscii;
  if (ext == "xyz" || ext == "txt" || ext == "csv" || ext == "dat") return RasterFormat::Xyz;
  return RasterFormat::Gdal;
}

bool gdalAvailable()
{
#ifdef NAMI_WITH_GDAL
  return true;
#else
  return false;
#endif
}

RasterFile::RasterFile(const std::string& path, RasterFormat format) : path_(path), format_(format)
{
  switch (format) {
    case RasterFormat::EsriAscii:
      geometry_ = readEsriAsciiGeometry(path);
      break;
    case RasterFormat::Xyz:
      geometry_ = readXyzGeometry(path);
      break;
    case RasterFormat::Gdal:
#ifdef NAMI_WITH_GDAL
      geometry_ = readGdalGeometry(path);
#else
      throw RasterError("'" + path +
                        "' needs GDAL, and this build has none (configure with GDAL installed, NAMI_WITH_GDAL=ON); "
                        "accepted without it: ESRI ASCII (.asc) and XYZ text");
#endif
      break;
  }
}

RasterWindow RasterFile::read(const IndexWindow& window) const
{
  switch (format_) {
    case RasterFormat::EsriAscii:
      return readEsriAsciiWindow(path_, window);
    case RasterFormat::Xyz:
      return readXyzWindow(path_, geometry_, window);
    case RasterFormat::Gdal:
      break;
  }
#ifdef NAMI_WITH_GDAL
  return readGdalWindow(path_, window);
#else
  throw RasterError("'" + path_ + "' needs GDAL, and this build has none");
#endif
}

}  // namespace nami
