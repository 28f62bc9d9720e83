#include "inundation/InundationMaps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <mpi.h>

#include "core/RawMpi.hpp"
#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "input/ValueText.hpp"
#include "inundation/DepthPicture.hpp"

namespace nami {

namespace {
const std::string path = "Nami/Output/Inundation Maps/";
constexpr double volumeScale = 4294967296.0;    // 2^32 per dx^Dim
constexpr double massScale = 4294967296.0;      // 2^32 per rho0 dx^Dim
constexpr double momentumScale = 4294967296.0;  // 2^32 per rho0 dx^Dim m/s
const double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<double> numbersOf(const Teuchos::ParameterList& list, const std::string& name)
{
  const auto a = list.get<Teuchos::Array<double>>(name);
  return std::vector<double>(a.begin(), a.end());
}

long long fixedPoint(double x, double scale)
{
  const double y = x * scale;
  constexpr double limit = 9.0e18;  // below 2^63: a blow-up's speeds saturate instead of wrapping
  return std::llround(std::max(-limit, std::min(limit, y)));
}
// Each rank's records for rank r in out[r], delivered: what this rank receives, in rank order.
std::vector<long long> sendToOwners(const std::vector<std::vector<long long>>& out, MPI_Comm comm)
{
  const int size = static_cast<int>(out.size());
  std::vector<int> sendCounts(size), recvCounts(size), sendOffsets(size + 1, 0), recvOffsets(size + 1, 0);
  for (int r = 0; r < size; ++r) sendCounts[r] = static_cast<int>(out[static_cast<std::size_t>(r)].size());
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) {
    sendOffsets[r + 1] = sendOffsets[r] + sendCounts[r];
    recvOffsets[r + 1] = recvOffsets[r] + recvCounts[r];
  }
  std::vector<long long> send, recv(static_cast<std::size_t>(recvOffsets[size]));
  send.reserve(static_cast<std::size_t>(sendOffsets[size]));
  for (const auto& o : out) send.insert(send.end(), o.begin(), o.end());
  MPI_Alltoallv(send.data(), sendCounts.data(), sendOffsets.data(), MPI_LONG_LONG, recv.data(), recvCounts.data(),
                recvOffsets.data(), MPI_LONG_LONG, comm);
  return recv;
}
}  // namespace

void declareInundationMapParameters(Teuchos::ParameterList& output, int dim)
{
  const double big = std::numeric_limits<double>::max();
  auto& m =
      addSublist(output, "Inundation Maps",
                 "Envelope rasters over the horizontal plane: maximum depth, depth-averaged speed and momentum "
                 "flux h u^2, arrival time and the inundated mask (doc/theory.md, Inundation maps); written at "
                 "checkpoints and at the end of the run as HDF5 + XDMF (ParaView) and ESRI ASCII / GeoTIFF (GIS)");
  addNumber(m, "Cell Size", 0.0, 0.0, big,
            "Side of the square cells (m), at least one particle spacing (2-4 spacings give smooth maps); 0 = no maps");
  addPointList(m, "Lower Corner", Teuchos::Array<double>(), dim - 1,
               "Lower corner of the grid, horizontal coordinates of the files (a terrain's raster coordinates: its "
               "Offset is undone); Dimension - 1 numbers; empty = the terrain's footprint");
  addPointList(m, "Upper Corner", Teuchos::Array<double>(), dim - 1,
               "Upper corner (as Lower Corner); the grid holds whole cells from the lower corner and reaches it "
               "within half a cell");
  addNumber(m, "Interval", 0.0, 0.0, big, "Simulated time between samples (s); 0 = every time step");
  addNumber(m, "Wet Depth", 0.0, 0.0, big,
            "Depth above which a cell is wet (m): for the arrival time, the inundated mask and the speed and flux "
            "maxima; 0 = half a particle spacing (a cell half covered by one layer of particles)");
  addBool(m, "ESRI ASCII", true, "Also write each map as an ESRI ASCII grid (.asc)");
  addBool(m, "GeoTIFF", false, "Also write each map as a GeoTIFF (.tif); needs a build with GDAL");
}

InundationMapSettings inundationMapsFromParameters(const Teuchos::ParameterList& m, int dim)
{
  InundationMapSettings s;
  s.cell = m.get<double>("Cell Size");
  s.interval = m.get<double>("Interval");
  s.wetDepth = m.get<double>("Wet Depth");
  s.esriAscii = m.get<bool>("ESRI ASCII");
  s.geoTiff = m.get<bool>("GeoTIFF");
  const auto lo = numbersOf(m, "Lower Corner"), hi = numbersOf(m, "Upper Corner");
  const std::size_t n = static_cast<std::size_t>(dim - 1);
  for (const auto& [name, v] : {std::pair{"Lower Corner", lo}, std::pair{"Upper Corner", hi}})
    if (!v.empty() && v.size() != n)
      throw InputError("parameter '" + path + name + "' has " + std::to_string(v.size()) +
                       " numbers; accepted: none or " + std::to_string(n) + " (horizontal coordinates)");
  if (lo.empty() != hi.empty())
    throw InputError("parameters '" + path + "Lower Corner' and '" + path +
                     "Upper Corner': one is given, the other not; accepted: both or neither");
  s.hasExtent = !lo.empty();
  for (std::size_t a = 0; a < n && s.hasExtent; ++a) {
    s.lower[a] = lo[a];
    s.upper[a] = hi[a];
    if (!(hi[a] > lo[a]))
      throw InputError("parameter '" + path + "Upper Corner' = " + numberText(hi[a]) + " on axis " + std::to_string(a) +
                       " is not above 'Lower Corner' = " + numberText(lo[a]) +
                       "; accepted: Upper > Lower on every axis");
  }
  if (s.cell > 0.0 && s.geoTiff && !geoTiffMapsAvailable())
    throw InputError("parameter '" + path + "GeoTIFF' = true, but this Nami was built without GDAL; accepted: " +
                     "false (the ESRI ASCII and HDF5 maps need nothing), or a build with NAMI_WITH_GDAL");
  return s;
}

void requireInundationMapGrid(const InundationMapSettings& s, double dx, bool terrain, int dim)
{
  const double c = s.cell;
  if (!(c >= dx * (1.0 - 1e-12)))
    throw InputError("parameter '" + path + "Cell Size' = " + numberText(c) + " is below the particle spacing " +
                     numberText(dx) + "; accepted: cells of at least one spacing (2-4 give smooth maps)");
  if (!terrain && !s.hasExtent)
    throw InputError("parameter '" + path +
                     "Lower Corner' is empty in a scene without terrain; accepted: the "
                     "grid's corners (Lower Corner and Upper Corner), which default to the footprint of a Terrain "
                     "scene only");
  for (int a = 0; a + 1 < dim && s.hasExtent; ++a)
    if (std::llround((s.upper[a] - s.lower[a]) / c) < 1)
      throw InputError("parameters '" + path + "Lower Corner' and '" + path + "Upper Corner': the grid is " +
                       numberText(s.upper[a] - s.lower[a]) + " wide on axis " + std::to_string(a) +
                       ", less than half a cell (" + numberText(c) + "); accepted: an extent of at least one cell");
}

template <int Dim>
InundationMaps<Dim>::InundationMaps(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                    const InundationMapSettings& settings, const std::array<double, 2>& offset,
                                    const std::array<double, 2>& lower, const std::array<double, 2>& upper, double dx,
                                    double rho0)
    : comm_(comm),
      settings_(settings),
      dx_(dx),
      rho0_(rho0),
      wetDepth_(settings.wetDepth > 0.0 ? settings.wetDepth : 0.5 * dx)
{
  const double c = settings.cell;
  requireInundationMapGrid(settings, dx, true, Dim);
  std::array<double, 2> lo{}, hi{};
  for (int a = 0; a + 1 < Dim; ++a) {
    lo[a] = settings.hasExtent ? settings.lower[a] : lower[a] + offset[a];
    hi[a] = settings.hasExtent ? settings.upper[a] : upper[a] + offset[a];
  }
  std::array<long long, 2> n{1, 1};
  for (int a = 0; a + 1 < Dim; ++a) {
    n[a] = std::llround((hi[a] - lo[a]) / c);
    if (n[a] < 1)
      throw InputError("parameters '" + path + "Lower Corner' and '" + path + "Upper Corner': the grid is " +
                       numberText(hi[a] - lo[a]) + " wide on axis " + std::to_string(a) + ", less than half a cell (" +
                       numberText(c) + "); accepted: an extent of at least one cell");
  }
  MapRaster g;
  g.x0 = lo[0];
  g.y0 = Dim == 3 ? lo[1] : 0.0;
  g.cell = c;
  g.columns = n[0];
  g.rows = n[1];
  grid_ = shareMapRows(g, rawMpiComm(*comm));
  localLower_ = {g.x0 - offset[0], g.y0 - (Dim == 3 ? offset[1] : 0.0)};
  const std::size_t cells = static_cast<std::size_t>(grid_.localRows * grid_.columns);
  maxDepth_.assign(cells, 0.0);
  maxSpeed_.assign(cells, 0.0);
  maxFlux_.assign(cells, 0.0);
  arrival_.assign(cells, nan);
  initialDepth_.assign(cells, 0.0);
  building_.assign(cells, 0);
}

template <int Dim>
void InundationMaps<Dim>::findBuildings(const ParticleSet<Dim>& particles)
{
  buildingsFound_ = true;
  if (!particles.hasField(fields::building)) return;
  const MPI_Comm comm = rawMpiComm(*comm_);
  int size = 1;
  MPI_Comm_size(comm, &size);
  const ConstFieldView x = particles.field(fields::position), tag = particles.field(fields::building);
  std::vector<std::vector<long long>> out(static_cast<std::size_t>(size));
  std::vector<long long> cells;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (tag(i) <= 0.0) continue;
    const long long ci = static_cast<long long>(std::floor((x(i, 0) - localLower_[0]) / grid_.cell));
    const long long cj = Dim == 3 ? static_cast<long long>(std::floor((x(i, 1) - localLower_[1]) / grid_.cell)) : 0;
    if (ci >= 0 && ci < grid_.columns && cj >= 0 && cj < grid_.rows) cells.push_back(cj * grid_.columns + ci);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  for (long long c : cells)
    out[static_cast<std::size_t>(((c / grid_.columns + 1) * size - 1) / grid_.rows)].push_back(c);
  const std::vector<long long> recv = sendToOwners(out, comm);
  for (long long c : recv) building_[static_cast<std::size_t>(c - grid_.firstRow * grid_.columns)] = 1;
}

template <int Dim>
void InundationMaps<Dim>::sample(const ParticleSet<Dim>& particles, double time)
{
  if (samples_ > 0 && settings_.interval > 0.0 && time < nextSample_ * (1.0 - 1e-12)) return;
  if (!buildingsFound_) findBuildings(particles);
  constexpr int H = Dim - 1;    // horizontal components
  constexpr int width = 3 + H;  // cell, volume, mass, momentum
  const MPI_Comm comm = rawMpiComm(*comm_);
  int size = 1;
  MPI_Comm_size(comm, &size);

  // This rank's particles, binned by cell in fixed point.
  const ConstFieldView x = particles.field(fields::position), kind = particles.field(fields::kind);
  const ConstFieldView m = particles.field(fields::mass);
  const ConstFieldView u = particles.field(fields::velocity);
  const double unitVolume = std::pow(dx_, Dim), unitMass = rho0_ * unitVolume;
  std::unordered_map<long long, std::array<long long, width - 1>> bins;
  for (int i = 0; i < particles.numOwned(); ++i) {
    if (kind(i) != static_cast<double>(ParticleKind::Fluid)) continue;
    const long long ci = static_cast<long long>(std::floor((x(i, 0) - localLower_[0]) / grid_.cell));
    const long long cj = Dim == 3 ? static_cast<long long>(std::floor((x(i, 1) - localLower_[1]) / grid_.cell)) : 0;
    if (ci < 0 || ci >= grid_.columns || cj < 0 || cj >= grid_.rows) continue;
    auto& b = bins[cj * grid_.columns + ci];
    b[0] += fixedPoint(m(i) / rho0_ / unitVolume, volumeScale);
    const double mi = m(i) / unitMass;
    b[1] += fixedPoint(mi, massScale);
    for (int a = 0; a < H; ++a) b[2 + a] += fixedPoint(mi * u(i, a), momentumScale);
  }
  // To the ranks holding the cells' rows.
  std::vector<std::vector<long long>> out(static_cast<std::size_t>(size));
  for (const auto& [cell, b] : bins) {
    const long long row = cell / grid_.columns;
    const int owner = static_cast<int>(((row + 1) * size - 1) / grid_.rows);
    auto& o = out[static_cast<std::size_t>(owner)];
    o.push_back(cell);
    o.insert(o.end(), b.begin(), b.end());
  }
  const std::vector<long long> recv = sendToOwners(out, comm);

  // Sum per cell (integers: in any order the same), then the envelopes.
  const std::size_t cells = maxDepth_.size();
  std::vector<long long> sums(cells * (width - 1), 0);
  const long long first = grid_.firstRow * grid_.columns;
  for (std::size_t k = 0; k < recv.size(); k += width) {
    const std::size_t c = static_cast<std::size_t>(recv[k] - first);
    for (int w = 0; w < width - 1; ++w) sums[c * (width - 1) + static_cast<std::size_t>(w)] += recv[k + 1 + w];
  }
  const double area = std::pow(grid_.cell, Dim - 1);
  for (std::size_t c = 0; c < cells; ++c) {
    const long long* s = &sums[c * (width - 1)];
    const double h = static_cast<double>(s[0]) / volumeScale * unitVolume / area;
    if (samples_ == 0) initialDepth_[c] = h;
    maxDepth_[c] = std::max(maxDepth_[c], h);
    if (!(h > wetDepth_) || s[1] <= 0) continue;
    double u2 = 0.0;
    for (int a = 0; a < H; ++a) {
      const double ua = static_cast<double>(s[2 + a]) / momentumScale / (static_cast<double>(s[1]) / massScale);
      u2 += ua * ua;
    }
    maxSpeed_[c] = std::max(maxSpeed_[c], std::sqrt(u2));
    maxFlux_[c] = std::max(maxFlux_[c], h * u2);
    if (std::isnan(arrival_[c])) arrival_[c] = time;
  }
  ++samples_;
  if (settings_.interval > 0.0)
    while (nextSample_ <= time * (1.0 + 1e-12)) nextSample_ += settings_.interval;
}

template <int Dim>
std::vector<double> InundationMaps<Dim>::inundated() const
{
  std::vector<double> mask(maxDepth_.size(), 0.0);
  for (std::size_t c = 0; c < mask.size(); ++c)
    mask[c] = !(initialDepth_[c] > wetDepth_) && maxDepth_[c] > wetDepth_ ? 1.0 : 0.0;
  return mask;
}

template <int Dim>
std::vector<MapLayer> InundationMaps<Dim>::layers() const
{
  return {{"max_depth", maxDepth_},   {"max_speed", maxSpeed_},   {"max_momentum_flux", maxFlux_},
          {"arrival_time", arrival_}, {"inundated", inundated()}, {"initial_depth", initialDepth_}};
}

template <int Dim>
void InundationMaps<Dim>::write(const std::string& directory, double time) const
{
  const MPI_Comm comm = rawMpiComm(*comm_);
  const auto all = layers();
  writeMapsHdf5(directory + "/inundation.h5", directory + "/inundation.xmf", grid_, all, time, comm);
  constexpr double nodata = -9999.0;
  for (std::size_t k = 0; k < 5; ++k) {  // the maps; the initial depth is for restarts
    if (settings_.esriAscii)
      writeEsriAsciiMap(directory + "/" + all[k].name + ".asc", grid_, all[k].values, nodata, comm);
    if (settings_.geoTiff) writeGeoTiffMap(directory + "/" + all[k].name + ".tif", grid_, all[k].values, nodata, comm);
  }
  writeDepthPicture(directory + "/max_depth.png", grid_, maxDepth_, initialDepth_, building_, wetDepth_, comm);
}

template <int Dim>
void InundationMaps<Dim>::writeState(const std::string& directory, double time) const
{
  writeMapsHdf5(directory + "/inundation_state.h5", "", grid_, layers(), time, rawMpiComm(*comm_));
}

template <int Dim>
bool InundationMaps<Dim>::resume(const std::string& directory, double time)
{
  std::vector<MapLayer> read = layers();
  double written = 0.0;
  if (!readMapsHdf5(directory + "/inundation_state.h5", grid_, read, written, rawMpiComm(*comm_))) return false;
  if (std::abs(written - time) > 1e-12 * std::max(1.0, std::abs(time))) return false;
  maxDepth_ = read[0].values;
  maxSpeed_ = read[1].values;
  maxFlux_ = read[2].values;
  arrival_ = read[3].values;
  initialDepth_ = read[5].values;
  samples_ = 1;
  return true;
}

template <int Dim>
std::vector<std::string> InundationMaps<Dim>::files() const
{
  std::vector<std::string> f{"inundation.h5", "inundation.xmf", "max_depth.png"};
  for (const auto& l : layers()) {
    if (l.name == "initial_depth") continue;
    if (settings_.esriAscii) f.push_back(l.name + ".asc");
    if (settings_.geoTiff) f.push_back(l.name + ".tif");
  }
  return f;
}

template class InundationMaps<2>;
template class InundationMaps<3>;

}  // namespace nami
