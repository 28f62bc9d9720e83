#include "scene/TerrainBed.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "input/InputValidation.hpp"
#include "input/ValueText.hpp"
#include "terrain/RasterError.hpp"

namespace nami {

namespace {
const std::string path = "Nami/Scene/Terrain/";

// Ten digits: raster coordinates read 0.35, not 0.35000000000000003.
std::string coordinateText(double x)
{
  std::ostringstream os;
  os << std::setprecision(10) << x;
  return os.str();
}

// The raster's horizontal box along the scene's horizontal axes (raster coordinates).
template <int Dim>
void rasterExtent(const RasterGeometry& g, ProfileSource profile, Point<Dim - 1>& lo, Point<Dim - 1>& hi)
{
  if (Dim == 3 || profile == ProfileSource::RasterRow) {
    lo[0] = g.x(0);
    hi[0] = g.x(g.columns - 1);
    if (Dim == 3) {
      lo[Dim - 2] = g.y(0);
      hi[Dim - 2] = g.y(g.rows - 1);
    }
  } else {
    lo[0] = g.y(0);
    hi[0] = g.y(g.rows - 1);
  }
}

template <int Dim>
std::string text(const Point<Dim - 1>& p)
{
  std::string t = "(";
  for (int a = 0; a + 1 < Dim; ++a) t += (a ? ", " : "") + coordinateText(p[a]);
  return t + ")";
}
}  // namespace

template <int Dim>
TerrainBed<Dim>::TerrainBed(const TerrainSettings<Dim>& settings, const std::string& fileParameter)
    : settings_(settings), parameter_(path + fileParameter)
{
  Horizontal lo{}, hi{};
  std::string source;
  if (Dim == 2 && settings.profile == ProfileSource::Deck) {
    lo[0] = settings.profileX.front();
    hi[0] = settings.profileX.back();
    source = "the profile 'Nami/Scene/Terrain/Profile X'";
  } else {
    try {
      file_.emplace(settings.file, rasterFormatFor(settings.file, settings.format));
    } catch (const RasterError& e) {
      throw InputError("parameter '" + parameter_ + "' = '" + settings.file + "': " + e.what());
    }
    const RasterGeometry& g = file_->geometry();
    rasterExtent<Dim>(g, settings.profile, lo, hi);
    source = "the raster '" + settings.file + "'";
    if (Dim == 2) {
      const bool row = settings.profile == ProfileSource::RasterRow;
      const double p = settings.profilePosition, first = row ? g.y(0) : g.x(0),
                   last = row ? g.y(g.rows - 1) : g.x(g.columns - 1);
      if (!(p >= first - 1e-9 * std::abs(first) && p <= last + 1e-9 * std::abs(last)))
        throw InputError("parameter '" + path + "Profile Position' = " + numberText(p) + " lies outside " + source +
                         " (" + (row ? "y" : "x") + " from " + numberText(first) + " to " + numberText(last) +
                         "); accepted: a position within the raster");
    }
  }
  if (settings.hasCrop) {
    for (int a = 0; a + 1 < Dim; ++a) {
      const double tol = 1e-9 * std::max(1.0, std::max(std::abs(lo[a]), std::abs(hi[a])));
      if (settings.cropLower[a] < lo[a] - tol || settings.cropUpper[a] > hi[a] + tol)
        throw InputError("parameters '" + path + "Crop Lower' " + text<Dim>(settings.cropLower) + " and '" + path +
                         "Crop Upper' " + text<Dim>(settings.cropUpper) + " reach outside " + source + ", " +
                         text<Dim>(lo) + " - " + text<Dim>(hi) + "; accepted: a crop inside it");
    }
    lo = settings.cropLower;
    hi = settings.cropUpper;
  }
  for (int a = 0; a + 1 < Dim; ++a) {
    lower_[a] = lo[a] - settings.offset[a];
    upper_[a] = hi[a] - settings.offset[a];
  }
}

template <int Dim>
void TerrainBed<Dim>::load(const Horizontal& lo, const Horizontal& hi)
{
  if (!file_) return;
  Horizontal l{}, h{};
  for (int a = 0; a + 1 < Dim; ++a) {  // raster coordinates, clipped to the footprint
    l[a] = std::max(lo[a], lower_[a]) + settings_.offset[a];
    h[a] = std::min(hi[a], upper_[a]) + settings_.offset[a];
    if (h[a] < l[a]) h[a] = l[a];
  }
  const RasterGeometry& g = file_->geometry();
  IndexWindow w;
  if (Dim == 3)
    w = coveringWindow(g, l[0], h[0], l[Dim - 2], h[Dim - 2]);
  else if (settings_.profile == ProfileSource::RasterRow)
    w = coveringWindow(g, l[0], h[0], settings_.profilePosition, settings_.profilePosition);
  else
    w = coveringWindow(g, settings_.profilePosition, settings_.profilePosition, l[0], h[0]);
  try {
    window_ = file_->read(w);
  } catch (const RasterError& e) {
    throw InputError("parameter '" + parameter_ + "' = '" + settings_.file + "': " + e.what());
  }
  for (long long j = w.row0; j < w.row0 + w.rows; ++j)
    for (long long i = w.column0; i < w.column0 + w.columns; ++i)
      if (std::isnan(window_.at(i, j)))
        throw InputError("parameter '" + parameter_ + "' = '" + settings_.file + "': NODATA at the node (" +
                         coordinateText(g.x(i)) + ", " + coordinateText(g.y(j)) +
                         ") under the footprint (raster coordinates); accepted: a crop ('Crop Lower', 'Crop Upper') "
                         "whose nodes all have data");
}

template <int Dim>
double TerrainBed<Dim>::profileElevation(double x) const
{
  const auto& X = settings_.profileX;
  const auto& Z = settings_.profileZ;
  if (x <= X.front()) return Z.front();
  if (x >= X.back()) return Z.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(X.begin(), X.end(), x) - X.begin());
  const double w = (x - X[k - 1]) / (X[k] - X[k - 1]);
  return (1.0 - w) * Z[k - 1] + w * Z[k];
}

template <int Dim>
double TerrainBed<Dim>::elevation(Horizontal h) const
{
  for (int a = 0; a + 1 < Dim; ++a) h[a] = std::min(std::max(h[a], lower_[a]), upper_[a]) + settings_.offset[a];
  double raw = 0.0;
  if (!file_)
    raw = profileElevation(h[0]);
  else if (Dim == 3)
    raw = window_.bilinear(h[0], h[Dim - 2]);
  else if (settings_.profile == ProfileSource::RasterRow)
    raw = window_.bilinear(h[0], settings_.profilePosition);
  else
    raw = window_.bilinear(settings_.profilePosition, h[0]);
  return settings_.verticalFactor * raw - settings_.offset[Dim - 1];
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(TerrainBed)

}  // namespace nami
