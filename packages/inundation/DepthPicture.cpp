#include "inundation/DepthPicture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/AgreedError.hpp"
#include "io/PngImage.hpp"

namespace nami {

namespace {
constexpr long long longSide = 1200;  // picture cells on the long side, at most

Rgb blend(Rgb a, Rgb b, double t)
{
  auto mix = [t](int x, int y) { return static_cast<std::uint8_t>(std::lround(x + (y - x) * t)); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

// Light to dark blue over [0, 1], through a middle blue (matplotlib's "Blues" ends).
Rgb water(double t)
{
  const Rgb light{198, 219, 239}, middle{66, 146, 198}, dark{8, 48, 107};
  t = std::min(1.0, std::max(0.0, t));
  return t < 0.5 ? blend(light, middle, 2.0 * t) : blend(middle, dark, 2.0 * t - 1.0);
}

std::string depthText(double h)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", h);
  return text;
}
}  // namespace

void writeDepthPicture(const std::string& path, const MapRaster& g, const std::vector<double>& maxDepth,
                       const std::vector<double>& initialDepth, const std::vector<char>& building, double wetDepth,
                       MPI_Comm comm)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const long long n = std::max(g.columns, g.rows);
  const long long wc = n > longSide ? std::max(1LL, g.columns * longSide / n) : g.columns;
  const long long hc = n > longSide ? std::max(1LL, g.rows * longSide / n) : g.rows;
  // This rank's picture cells: (index, depth, 0 ground | 1 building | 2 sea), south row first.
  std::vector<double> mine;
  for (long long b = 0; b < hc; ++b) {
    const long long j = (2 * b + 1) * g.rows / (2 * hc);
    if (j < g.firstRow || j >= g.firstRow + g.localRows) continue;
    for (long long a = 0; a < wc; ++a) {
      const long long i = (2 * a + 1) * g.columns / (2 * wc);
      const std::size_t c = static_cast<std::size_t>((j - g.firstRow) * g.columns + i);
      const double what = building[c] ? 1.0 : initialDepth[c] > wetDepth ? 2.0 : 0.0;
      mine.insert(mine.end(), {static_cast<double>(b * wc + a), maxDepth[c], what});
    }
  }
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size) + 1, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  std::vector<double> all(rank == 0 ? static_cast<std::size_t>(offsets[size]) : 0);
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, comm);

  std::string error;
  if (rank == 0) {
    const std::size_t cells = static_cast<std::size_t>(wc * hc);
    std::vector<double> depth(cells, 0.0);
    std::vector<char> built(cells, 0), sea(cells, 0);
    for (std::size_t k = 0; k + 2 < all.size(); k += 3) {
      const std::size_t c = static_cast<std::size_t>(all[k]);
      depth[c] = all[k + 1];
      built[c] = all[k + 2] == 1.0;
      sea[c] = all[k + 2] == 2.0;
    }
    double deepest = 2.0 * wetDepth;  // over the inundated land
    for (std::size_t c = 0; c < cells; ++c)
      if (!built[c] && !sea[c]) deepest = std::max(deepest, depth[c]);
    // Pixels per cell: the map about 1000 pixels on its long side; a map one row high (2D) stays 60 high.
    const int s = static_cast<int>(std::max(1LL, std::min(16LL, 1000 / std::max(wc, hc))));
    const int sy = hc * s < 60 ? static_cast<int>((60 + hc - 1) / hc) : s;
    const int margin = 12, mapW = static_cast<int>(wc) * s, mapH = static_cast<int>(hc) * sy;
    const int width = std::max(mapW, 420) + 2 * margin, height = mapH + 2 * margin + 56;
    PngImage image(width, height);
    const Rgb sand{236, 226, 198}, roof{120, 120, 120}, outline{0, 0, 0}, seaColour{190, 200, 212};
    auto cellAt = [&](long long a, long long b) { return static_cast<std::size_t>(b * wc + a); };
    for (long long b = 0; b < hc; ++b)
      for (long long a = 0; a < wc; ++a) {
        const std::size_t c = cellAt(a, b);
        const Rgb colour = built[c]              ? roof
                           : sea[c]              ? seaColour
                           : depth[c] > wetDepth ? water((depth[c] - wetDepth) / (deepest - wetDepth))
                                                 : sand;
        const int x0 = margin + static_cast<int>(a) * s, y0 = margin + static_cast<int>(hc - 1 - b) * sy;
        image.fill(x0, y0, x0 + s, y0 + sy, colour);
        if (!built[c]) continue;
        // Outline the building's cells where they meet other cells.
        const bool west = a == 0 || !built[cellAt(a - 1, b)], east = a + 1 == wc || !built[cellAt(a + 1, b)];
        const bool south = b == 0 || !built[cellAt(a, b - 1)], north = b + 1 == hc || !built[cellAt(a, b + 1)];
        const int t = std::max(1, s / 4);
        if (west) image.fill(x0, y0, x0 + t, y0 + sy, outline);
        if (east) image.fill(x0 + s - t, y0, x0 + s, y0 + sy, outline);
        if (north) image.fill(x0, y0, x0 + s, y0 + t, outline);
        if (south) image.fill(x0, y0 + sy - t, x0 + s, y0 + sy, outline);
      }
    // The legend: sea and dry ground, then the inundated land from the wet depth to the deepest.
    const int barY = margin + mapH + 14, barW = 300, barX = margin + 150;
    const Rgb ink{30, 30, 30};
    image.fill(margin, barY, margin + 24, barY + 14, seaColour);
    image.text(margin + 28, barY + 1, "sea", 2, ink);
    image.fill(margin + 70, barY, margin + 94, barY + 14, sand);
    image.text(margin + 98, barY + 1, "dry", 2, ink);
    for (int x = 0; x < barW; ++x) image.fill(barX + x, barY, barX + x + 1, barY + 14, water(x / double(barW - 1)));
    image.text(barX, barY + 20, depthText(wetDepth), 2, ink);
    const std::string top = depthText(deepest) + " m";
    image.text(barX + barW - PngImage::textWidth(top, 2), barY + 20, top, 2, ink);
    image.text(barX + barW + 12, barY, "max depth", 2, ink);
    try {
      image.write(path);
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
  }
  error = agreedError(comm, error);
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace nami
