#include "terrain/EsriAsciiGrid.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include "terrain/RasterError.hpp"
#include "terrain/TextNumbers.hpp"

namespace nami {

namespace {
const char* accepted =
    "; accepted: an ESRI ASCII grid, header lines ncols, nrows, xllcorner|xllcenter, yllcorner|yllcenter, "
    "cellsize, [NODATA_value] in any order, then nrows lines of ncols numbers, north first";

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

struct Header {
  RasterGeometry geometry;
  bool hasNodata = false;
  double nodata = 0.0;
};

// Reads the header lines; leaves `in` on the first data line (already read).
Header readHeader(TextNumbers& in)
{
  std::map<std::string, double> keys;
  bool more = in.nextLine();
  while (more && (in.words().empty() || !in.isNumber(0))) {
    if (!in.words().empty()) {
      if (in.words().size() != 2) throw RasterError(in.where() + "a header line must be 'key value'" + accepted);
      const std::string key = lower(in.words()[0]);
      if (keys.count(key)) throw RasterError(in.where() + "'" + in.words()[0] + "' given twice" + accepted);
      keys[key] = in.number(1, accepted);
    }
    more = in.nextLine();
  }
  auto need = [&](const std::string& a, const std::string& b) {
    if (keys.count(a) + keys.count(b) != 1)
      throw RasterError("'" + in.path() + "': the header needs exactly one of '" + a + "'" +
                        (b.empty() ? "" : " and '" + b + "'") + accepted);
    return keys.count(a) ? a : b;
  };
  Header h;
  auto& g = h.geometry;
  const double columns = keys[need("ncols", "")], rows = keys[need("nrows", "")];
  g.dx = g.dy = keys[need("cellsize", "")];
  if (!(columns >= 1 && rows >= 1 && columns == std::floor(columns) && rows == std::floor(rows)))
    throw RasterError("'" + in.path() + "': ncols and nrows must be whole numbers >= 1" + accepted);
  if (!(g.dx > 0.0 && std::isfinite(g.dx))) throw RasterError("'" + in.path() + "': cellsize must be > 0" + accepted);
  g.columns = static_cast<long long>(columns);
  g.rows = static_cast<long long>(rows);
  const std::string xKey = need("xllcorner", "xllcenter"), yKey = need("yllcorner", "yllcenter");
  g.x0 = keys[xKey] + (xKey == "xllcorner" ? 0.5 * g.dx : 0.0);
  g.y0 = keys[yKey] + (yKey == "yllcorner" ? 0.5 * g.dy : 0.0);
  for (const auto& k : keys)
    if (k.first != "ncols" && k.first != "nrows" && k.first != "cellsize" && k.first != xKey && k.first != yKey &&
        k.first != "nodata_value")
      throw RasterError("'" + in.path() + "': unknown header key '" + k.first + "'" + accepted);
  if (keys.count("nodata_value")) {
    h.hasNodata = true;
    h.nodata = keys["nodata_value"];
  }
  if (!more) throw RasterError("'" + in.path() + "': no values after the header" + accepted);
  return h;
}
}  // namespace

RasterGeometry readEsriAsciiGeometry(const std::string& path)
{
  TextNumbers in(path);
  return readHeader(in).geometry;
}

RasterWindow readEsriAsciiWindow(const std::string& path, const IndexWindow& window)
{
  TextNumbers in(path);
  const Header h = readHeader(in);
  RasterWindow out;
  out.geometry = h.geometry;
  out.window = window;
  out.values.assign(static_cast<std::size_t>(window.columns * window.rows), 0.0);
  if (window.columns == 0) return out;
  const long long n = h.geometry.columns;
  // File row r holds raster row j = rows - 1 - r; the window's southern row is the last one needed.
  const long long lastValue = (h.geometry.rows - window.row0) * n;
  long long k = 0;
  do {
    for (std::size_t w = 0; w < in.words().size(); ++w, ++k) {
      if (k >= h.geometry.rows * n)
        throw RasterError(in.where() + "more values than nrows x ncols = " + std::to_string(h.geometry.rows * n) +
                          accepted);
      const long long i = k % n, j = h.geometry.rows - 1 - k / n;
      if (i < window.column0 || i >= window.column0 + window.columns || j < window.row0 ||
          j >= window.row0 + window.rows) {
        if (!in.isNumber(w)) in.number(w, accepted);  // throws, naming the line
        continue;
      }
      double v = in.number(w, accepted);
      if (h.hasNodata && v == h.nodata) v = std::numeric_limits<double>::quiet_NaN();
      out.values[static_cast<std::size_t>((j - window.row0) * window.columns + (i - window.column0))] = v;
    }
    if (k >= lastValue) return out;
  } while (in.nextLine());
  throw RasterError("'" + path + "': the file ends after " + std::to_string(k) + " values, line " +
                    std::to_string(in.lineNumber()) + "; nrows x ncols = " + std::to_string(h.geometry.rows * n) +
                    " expected" + accepted);
}

}  // namespace nami
