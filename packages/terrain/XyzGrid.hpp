#pragma once
// A regular grid stored as "x y z" text rows in any order (commas or
// whitespace between the numbers), with one optional header line (a first
// line that is not three numbers). The x and y values of the rows must make
// a complete regular grid: every node once. The values are returned as
// stored; a sign convention (depth positive down) is the caller's.
#include <string>

#include "terrain/RasterGrid.hpp"

namespace nami {

/// The grid the rows span: two scans (extent and count, then the spacing: the
/// smallest nonzero offset from the first node on each axis). Throws
/// RasterError for a malformed line (naming it), or when the row count is not
/// that of the regular grid the extent and spacing give.
RasterGeometry readXyzGeometry(const std::string& path);

/// One more scan that keeps only the rows inside `window`; throws RasterError
/// naming the line of a row off the grid's nodes or of a node given twice,
/// and naming a node of the window no row gives.
RasterWindow readXyzWindow(const std::string& path, const RasterGeometry& geometry, const IndexWindow& window);

}  // namespace nami
