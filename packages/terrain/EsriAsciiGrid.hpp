#pragma once
// ESRI ASCII grid (.asc): a header of "key value" lines, in any order and
// case: ncols, nrows, xllcorner or xllcenter, yllcorner or yllcenter,
// cellsize, and optionally NODATA_value; then nrows x ncols values, the
// northernmost row first. A corner places the south-west node half a cell
// inside it. Values equal to NODATA_value read as NaN.
#include <string>

#include "terrain/RasterGrid.hpp"

namespace nami {

/// The grid of the file's header; throws RasterError naming the line of a
/// malformed header and the keys it lacks.
RasterGeometry readEsriAsciiGeometry(const std::string& path);

/// The values of `window`: the file is scanned up to the window's southern
/// row, and only the window is stored. Throws RasterError naming the line of
/// a value that is no number, or the file's end when rows are missing.
RasterWindow readEsriAsciiWindow(const std::string& path, const IndexWindow& window);

}  // namespace nami
