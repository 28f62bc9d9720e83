#pragma once
// A regular raster of values on nodes: node (i, j) lies at
// (x0 + i dx, y0 + j dy), i = 0 .. columns-1 along x, j = 0 .. rows-1 along
// y from south to north, whatever order the file stores its rows in. Readers
// return windows of it (RasterWindow): the sub-grid that covers a box, so
// that a rank holds only what its part of a scene needs.
#include <vector>

namespace nami {

struct RasterGeometry {
  long long columns = 0;
  long long rows = 0;
  double x0 = 0.0;  ///< x of the south-west node (a node centre, not a cell corner)
  double y0 = 0.0;
  double dx = 0.0;  ///< node spacing along x, > 0
  double dy = 0.0;

  double x(long long i) const { return x0 + static_cast<double>(i) * dx; }
  double y(long long j) const { return y0 + static_cast<double>(j) * dy; }
};

/// Nodes [column0, column0 + columns) x [row0, row0 + rows) of a raster.
struct IndexWindow {
  long long column0 = 0;
  long long row0 = 0;
  long long columns = 0;
  long long rows = 0;
};

/// The smallest window whose nodes surround every point of [xlo, xhi] x
/// [ylo, yhi] for bilinear interpolation (the nodes on either side of each
/// end), clamped to the raster. Empty (0 columns or rows) when the box misses
/// the raster entirely.
IndexWindow coveringWindow(const RasterGeometry& g, double xlo, double xhi, double ylo, double yhi);

/// Whether the box lies within the raster's nodes' extent [x(0), x(columns-1)] x [y(0), y(rows-1)].
bool rasterContains(const RasterGeometry& g, double xlo, double xhi, double ylo, double yhi);

struct RasterWindow {
  RasterGeometry geometry;  ///< of the whole raster
  IndexWindow window;
  std::vector<double> values;  ///< window.rows x window.columns, by rows from south; NaN = NODATA

  /// The value of node (i, j), global indices inside the window.
  double at(long long i, long long j) const
  {
    return values[static_cast<std::size_t>((j - window.row0) * window.columns + (i - window.column0))];
  }
  /// Bilinear interpolation between the four nodes around (x, y); a point
  /// beyond the window's nodes takes the value at the nearest point on their
  /// extent. NaN when one of the four is NODATA.
  double bilinear(double x, double y) const;
};

}  // namespace nami
