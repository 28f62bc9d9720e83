#include "terrain/XyzGrid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terrain/RasterError.hpp"
#include "terrain/TextNumbers.hpp"

namespace nami {

namespace {
const char* accepted =
    "; accepted: rows of three numbers 'x y z' (any order, one optional header line) whose x and y make a "
    "complete regular grid";

// Calls row(x, y, z) for every data row; skips blank lines and a header on line 1.
template <class Row>
void forEachRow(TextNumbers& in, Row&& row)
{
  while (in.nextLine()) {
    const auto& w = in.words();
    if (w.empty()) continue;
    if (in.lineNumber() == 1 && !(w.size() == 3 && in.isNumber(0) && in.isNumber(1) && in.isNumber(2))) continue;
    if (w.size() != 3)
      throw RasterError(in.where() + std::to_string(w.size()) + " values where 'x y z' was expected" + accepted);
    const double x = in.number(0, accepted), y = in.number(1, accepted), z = in.number(2, accepted);
    if (!std::isfinite(x) || !std::isfinite(y)) throw RasterError(in.where() + "x and y must be finite" + accepted);
    row(x, y, z);
  }
}
}  // namespace

RasterGeometry readXyzGeometry(const std::string& path)
{
  double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
  long long count = 0;
  {
    TextNumbers in(path);
    forEachRow(in, [&](double x, double y, double) {
      xlo = std::min(xlo, x);
      xhi = std::max(xhi, x);
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
      ++count;
    });
  }
  if (count == 0) throw RasterError("'" + path + "': no 'x y z' rows" + accepted);
  // Offsets below this fraction of the extent are rounding noise of one node, not a spacing.
  const double tx = 1e-9 * std::max(1.0, std::max(std::abs(xlo), std::abs(xhi)));
  const double ty = 1e-9 * std::max(1.0, std::max(std::abs(ylo), std::abs(yhi)));
  double sx = HUGE_VAL, sy = HUGE_VAL;
  {
    TextNumbers in(path);
    forEachRow(in, [&](double x, double y, double) {
      if (x - xlo > tx) sx = std::min(sx, x - xlo);
      if (y - ylo > ty) sy = std::min(sy, y - ylo);
    });
  }
  RasterGeometry g;
  g.x0 = xlo;
  g.y0 = ylo;
  g.columns = sx == HUGE_VAL ? 1 : std::llround((xhi - xlo) / sx) + 1;
  g.rows = sy == HUGE_VAL ? 1 : std::llround((yhi - ylo) / sy) + 1;
  g.dx = sx == HUGE_VAL ? (sy == HUGE_VAL ? 1.0 : sy) : (xhi - xlo) / static_cast<double>(g.columns - 1);
  g.dy = sy == HUGE_VAL ? g.dx : (yhi - ylo) / static_cast<double>(g.rows - 1);
  if (g.columns * g.rows != count)
    throw RasterError("'" + path + "': " + std::to_string(count) + " rows, but x from " + std::to_string(xlo) + " to " +
                      std::to_string(xhi) + " and y from " + std::to_string(ylo) + " to " + std::to_string(yhi) +
                      " at the smallest spacings make a grid of " + std::to_string(g.columns) + " x " +
                      std::to_string(g.rows) + " nodes" + accepted);
  return g;
}

RasterWindow readXyzWindow(const std::string& path, const RasterGeometry& geometry, const IndexWindow& window)
{
  RasterWindow out;
  out.geometry = geometry;
  out.window = window;
  const auto cells = static_cast<std::size_t>(window.columns * window.rows);
  out.values.assign(cells, std::numeric_limits<double>::quiet_NaN());
  std::vector<char> seen(cells, 0);
  TextNumbers in(path);
  forEachRow(in, [&](double x, double y, double z) {
    const double fi = (x - geometry.x0) / geometry.dx, fj = (y - geometry.y0) / geometry.dy;
    const long long i = std::llround(fi), j = std::llround(fj);
    if (std::abs(fi - static_cast<double>(i)) > 1e-3 || std::abs(fj - static_cast<double>(j)) > 1e-3)
      throw RasterError(in.where() + "(" + in.words()[0] + ", " + in.words()[1] + ") is off the grid of spacing " +
                        std::to_string(geometry.dx) + " x " + std::to_string(geometry.dy) + accepted);
    if (i < window.column0 || i >= window.column0 + window.columns || j < window.row0 || j >= window.row0 + window.rows)
      return;
    const auto k = static_cast<std::size_t>((j - window.row0) * window.columns + (i - window.column0));
    if (seen[k])
      throw RasterError(in.where() + "the node (" + in.words()[0] + ", " + in.words()[1] + ") again" + accepted);
    seen[k] = 1;
    out.values[k] = z;
  });
  for (std::size_t k = 0; k < cells; ++k)
    if (!seen[k]) {
      const long long i = window.column0 + static_cast<long long>(k) % window.columns;
      const long long j = window.row0 + static_cast<long long>(k) / window.columns;
      throw RasterError("'" + path + "': no row gives the node (" + std::to_string(geometry.x(i)) + ", " +
                        std::to_string(geometry.y(j)) + ")" + accepted);
    }
  return out;
}

}  // namespace nami
