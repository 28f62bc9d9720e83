#pragma once
// Any raster GDAL opens (GeoTIFF, ...), band 1, through GDAL's raster API:
// only the window is read. The geotransform must be north-up (no rotation
// terms); GDAL's pixel (c, r) becomes node (c, rows - 1 - r) when rows run
// south (negative pixel height), and its centre is the node. Pixels equal to
// the band's no-data value read as NaN. Built only with NAMI_WITH_GDAL.
#include <string>

#include "terrain/RasterGrid.hpp"

namespace nami {

/// Throws RasterError when GDAL cannot open the file or its geotransform is rotated.
RasterGeometry readGdalGeometry(const std::string& path);

RasterWindow readGdalWindow(const std::string& path, const IndexWindow& window);

}  // namespace nami
