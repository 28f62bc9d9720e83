#include "terrain/GdalRaster.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include <gdal_priv.h>

#include "terrain/RasterError.hpp"

namespace nami {

namespace {
struct Closer {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, Closer>;

struct Opened {
  Dataset dataset;
  RasterGeometry geometry;
  bool southFirst = false;  ///< pixel rows run south to north (positive pixel height)
};

Opened open(const std::string& path)
{
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  Opened o;
  o.dataset.reset(static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly)));
  CPLPopErrorHandler();
  if (!o.dataset)
    throw RasterError("GDAL cannot open '" + path + "' (" + CPLGetLastErrorMsg() +
                      "); accepted: a raster file in a format GDAL reads (GeoTIFF, ...)");
  if (o.dataset->GetRasterCount() < 1) throw RasterError("'" + path + "' has no raster band");
  double t[6] = {0.0, 1.0, 0.0, 0.0, 0.0, -1.0};
  o.dataset->GetGeoTransform(t);  // without one, GDAL's default (pixel coordinates) is kept
  if (t[2] != 0.0 || t[4] != 0.0)
    throw RasterError("'" + path + "': a rotated geotransform; accepted: a north-up raster (no rotation terms)");
  auto& g = o.geometry;
  g.columns = o.dataset->GetRasterXSize();
  g.rows = o.dataset->GetRasterYSize();
  g.dx = std::abs(t[1]);
  g.dy = std::abs(t[5]);
  o.southFirst = t[5] > 0.0;
  g.x0 = t[0] + 0.5 * t[1];
  g.y0 = o.southFirst ? t[3] + 0.5 * t[5] : t[3] + (static_cast<double>(g.rows) - 0.5) * t[5];
  if (t[1] < 0.0) throw RasterError("'" + path + "': negative pixel width; accepted: columns running east");
  return o;
}
}  // namespace

RasterGeometry readGdalGeometry(const std::string& path)
{
  return open(path).geometry;
}

RasterWindow readGdalWindow(const std::string& path, const IndexWindow& window)
{
  Opened o = open(path);
  RasterWindow out;
  out.geometry = o.geometry;
  out.window = window;
  out.values.assign(static_cast<std::size_t>(window.columns * window.rows), 0.0);
  if (window.columns == 0) return out;
  GDALRasterBand* band = o.dataset->GetRasterBand(1);
  const long long pixelRow0 = o.southFirst ? window.row0 : o.geometry.rows - window.row0 - window.rows;
  if (band->RasterIO(GF_Read, static_cast<int>(window.column0), static_cast<int>(pixelRow0),
                     static_cast<int>(window.columns), static_cast<int>(window.rows), out.values.data(),
                     static_cast<int>(window.columns), static_cast<int>(window.rows), GDT_Float64, 0, 0,
                     nullptr) != CE_None)
    throw RasterError("GDAL cannot read '" + path + "' (" + CPLGetLastErrorMsg() + ")");
  if (!o.southFirst)  // pixel rows run north to south: reverse them
    for (long long r = 0; r < window.rows / 2; ++r)
      std::swap_ranges(out.values.begin() + r * window.columns, out.values.begin() + (r + 1) * window.columns,
                       out.values.begin() + (window.rows - 1 - r) * window.columns);
  int hasNodata = 0;
  const double nodata = band->GetNoDataValue(&hasNodata);
  if (hasNodata)
    for (double& v : out.values)
      if (v == nodata) v = std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace nami
