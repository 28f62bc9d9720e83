#include "scene/TerrainBuildings.hpp"

#include <algorithm>
#include <cmath>

#include "input/InputValidation.hpp"
#include "input/ValueText.hpp"

namespace nami {

namespace {
const std::string parameter = "Nami/Scene/Terrain/Buildings/File";

// The columns along one axis whose centres first + i dx lie in [lo, hi], clipped to [i0, i1).
void columnRange(double lo, double hi, double first, double dx, long long i0, long long i1, long long& a, long long& b)
{
  a = std::max(i0, static_cast<long long>(std::ceil((lo - first) / dx)));
  b = std::min(i1, static_cast<long long>(std::floor((hi - first) / dx)) + 1);
}
}  // namespace

TerrainBuildings::TerrainBuildings(const TerrainSettings<3>& settings, const LatticeColumns& grid, long long first,
                                   long long end)
    : file_(settings.buildingsFile),
      verticalFactor_(std::abs(settings.verticalFactor)),
      offsetUp_(settings.offset[2]),
      grid_(grid),
      first_(first),
      at_(static_cast<std::size_t>(std::max(0LL, end - first)), -1)
{
  const PlanePoint offset{settings.offset[0], settings.offset[1]};
  // Rows of columns this rank's range touches.
  const long long row0 = first / grid.nx, row1 = end > first ? (end - 1) / grid.nx + 1 : row0;
  auto keep = [&](const Footprint& f) {
    long long i0, i1, j0, j1;
    columnRange(f.lower[0] - offset[0], f.upper[0] - offset[0], grid.first[0], grid.dx, grid.i0, grid.i1, i0, i1);
    columnRange(f.lower[1] - offset[1], f.upper[1] - offset[1], grid.first[1], grid.dx, grid.j0, grid.j1, j0, j1);
    return i0 < i1 && j0 < j1 && j0 < row1 && j1 > row0;
  };
  FootprintFile read;
  try {
    FootprintOptions options = settings.buildings;
    options.defaultHeight *= verticalFactor_;
    read = readFootprints(file_, options, keep);
  } catch (const FootprintError& e) {
    throw InputError("parameter '" + parameter + "' = '" + file_ + "': " + e.what());
  }
  features_ = read.features;
  for (Footprint& f : read.kept) {
    for (auto& ring : f.rings)
      for (auto& p : ring)
        for (int a = 0; a < 2; ++a) p[a] -= offset[a];
    for (int a = 0; a < 2; ++a) {
      f.lower[a] -= offset[a];
      f.upper[a] -= offset[a];
    }
    Placed b;
    long long i0, i1, j0, j1;
    columnRange(f.lower[0], f.upper[0], grid.first[0], grid.dx, grid.i0, grid.i1, i0, i1);
    columnRange(f.lower[1], f.upper[1], grid.first[1], grid.dx, grid.j0, grid.j1, j0, j1);
    for (long long j = j0; j < j1; ++j)
      for (long long i = i0; i < i1; ++i)
        if (f.contains(grid.centre(i, j))) b.columns.push_back(j * grid.nx + i);
    if (b.columns.empty()) continue;
    b.footprint = std::move(f);
    placed_.push_back(std::move(b));
  }
}

bool TerrainBuildings::bounds(PlanePoint& lower, PlanePoint& upper) const
{
  if (placed_.empty()) return false;
  lower = {HUGE_VAL, HUGE_VAL};
  upper = {-HUGE_VAL, -HUGE_VAL};
  for (const Placed& b : placed_)
    for (long long c : b.columns) {
      const PlanePoint h = grid_.centre(c % grid_.nx, c / grid_.nx);
      for (int a = 0; a < 2; ++a) {
        lower[a] = std::min(lower[a], h[a]);
        upper[a] = std::max(upper[a], h[a]);
      }
    }
  return true;
}

void TerrainBuildings::standOn(const std::function<double(const PlanePoint&)>& bed)
{
  for (std::size_t k = 0; k < placed_.size(); ++k) {
    Placed& b = placed_[k];
    const Footprint& f = b.footprint;
    double base = HUGE_VAL;
    for (long long c : b.columns) base = std::min(base, bed(grid_.centre(c % grid_.nx, c / grid_.nx)));
    b.roof = f.hasRoof ? verticalFactor_ * f.roof - offsetUp_ : base + verticalFactor_ * f.height;
    if (!(b.roof > base))
      throw InputError("parameter '" + parameter + "' = '" + file_ + "': building '" + f.id + "' (feature " +
                       std::to_string(f.index) + ") has its roof at " + numberText(b.roof) +
                       " (local), not above its base, the lowest bed under it, at " + numberText(base) +
                       "; accepted: roofs above the ground");
    // Where footprints overlap, the higher roof stands (the same on every rank).
    for (long long c : b.columns) {
      if (c < first_ || c >= first_ + static_cast<long long>(at_.size())) continue;
      int& here = at_[static_cast<std::size_t>(c - first_)];
      if (here < 0 || placed_[static_cast<std::size_t>(here)].roof < b.roof) here = static_cast<int>(k);
    }
  }
}

long long TerrainBuildings::buildingAt(long long c) const
{
  const int k = at_[static_cast<std::size_t>(c - first_)];
  return k < 0 ? -1 : static_cast<long long>(placed_[static_cast<std::size_t>(k)].footprint.index);
}

double TerrainBuildings::roofAt(long long c) const
{
  const int k = at_[static_cast<std::size_t>(c - first_)];
  return k < 0 ? -HUGE_VAL : placed_[static_cast<std::size_t>(k)].roof;
}

long long TerrainBuildings::firstColumnsIn(long long owned0, long long owned1) const
{
  long long n = 0;
  for (const Placed& b : placed_) n += b.columns.front() >= owned0 && b.columns.front() < owned1;
  return n;
}

std::vector<std::pair<long long, std::string>> TerrainBuildings::idsOfFirstColumnsIn(long long owned0,
                                                                                     long long owned1) const
{
  std::vector<std::pair<long long, std::string>> ids;
  for (const Placed& b : placed_)
    if (b.columns.front() >= owned0 && b.columns.front() < owned1)
      ids.emplace_back(static_cast<long long>(b.footprint.index), b.footprint.id);
  return ids;
}

}  // namespace nami
