#include "terrain/RasterGrid.hpp"

#include <algorithm>
#include <cmath>

namespace nami {

namespace {
// Node indices [first, last] surrounding [lo, hi] on one axis of n nodes.
void coveringRange(double origin, double spacing, long long n, double lo, double hi, long long& first, long long& count)
{
  const double tolerance = 1e-9;  // a box edge on a node needs no node beyond it
  first = static_cast<long long>(std::floor((lo - origin) / spacing + tolerance));
  long long last = static_cast<long long>(std::ceil((hi - origin) / spacing - tolerance));
  first = std::max(0LL, first);
  last = std::min(n - 1, last);
  count = std::max(0LL, last - first + 1);
}

// The cell [k, k + 1] holding t (in node units) and the weight of node k + 1, clamped to [0, n - 1].
void cellOf(double t, long long first, long long n, long long& k, double& w)
{
  const double last = static_cast<double>(first + n - 1);
  t = std::min(std::max(t, static_cast<double>(first)), last);
  if (n == 1) {
    k = first;
    w = 0.0;
    return;
  }
  k = std::min(static_cast<long long>(std::floor(t)), first + n - 2);
  w = t - static_cast<double>(k);
}
}  // namespace

IndexWindow coveringWindow(const RasterGeometry& g, double xlo, double xhi, double ylo, double yhi)
{
  IndexWindow w;
  coveringRange(g.x0, g.dx, g.columns, xlo, xhi, w.column0, w.columns);
  coveringRange(g.y0, g.dy, g.rows, ylo, yhi, w.row0, w.rows);
  if (w.columns == 0 || w.rows == 0) w.columns = w.rows = 0;
  return w;
}

bool rasterContains(const RasterGeometry& g, double xlo, double xhi, double ylo, double yhi)
{
  const double tx = 1e-9 * g.dx, ty = 1e-9 * g.dy;
  return xlo >= g.x(0) - tx && xhi <= g.x(g.columns - 1) + tx && ylo >= g.y(0) - ty && yhi <= g.y(g.rows - 1) + ty;
}

double RasterWindow::bilinear(double x, double y) const
{
  long long i = 0, j = 0;
  double wx = 0.0, wy = 0.0;
  cellOf((x - geometry.x0) / geometry.dx, window.column0, window.columns, i, wx);
  cellOf((y - geometry.y0) / geometry.dy, window.row0, window.rows, j, wy);
  const long long i1 = std::min(i + 1, window.column0 + window.columns - 1);
  const long long j1 = std::min(j + 1, window.row0 + window.rows - 1);
  return (1.0 - wy) * ((1.0 - wx) * at(i, j) + wx * at(i1, j)) + wy * ((1.0 - wx) * at(i, j1) + wx * at(i1, j1));
}

}  // namespace nami
