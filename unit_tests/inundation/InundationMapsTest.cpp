// Inundation maps against what the particles were made to hold. Fluid
// particles stand in lattice columns of spacing dx, 2 x 2 columns to a cell
// of 2 dx (2 columns to a cell in 2D), L levels deep in a cell, with
// densities that vary from particle to particle and one velocity per cell,
// handed out to the ranks round robin so that every cell's sums come from
// several ranks. Two samples, the second deeper and faster in some cells and
// wetting a dry one. Checked, cell by cell, against sums taken here:
//   depth = sum m/rho0 / A (the particles' densities do not count), speed = |horizontal velocity| (the vertical one
//   left out), flux = h speed^2, maxima over the samples, arrival = the first
//   wet sample, inundated = dry at the first and wet later; a fast spray
//   particle in a dry cell gives it no speed; walls and particles outside the
//   grid count for nothing;
// a building's particles mark their cell; the same maps to the bit as one
// rank computes alone; the PNG picture is written; the ESRI ASCII file
// (north row first, header in the files' coordinates), the GeoTIFF (built
// with GDAL) and the HDF5 file (read back by resume()) hold them.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "inundation/InundationMaps.hpp"

#ifdef NAMI_TEST_READS_GEOTIFF
#include <gdal_priv.h>
#endif

namespace {
using namespace nami;

constexpr double dx = 0.1, rho0 = 1000.0, cell = 0.2;
const std::array<double, 2> offset{100.0, 50.0};  // raster coordinates of the local origin
constexpr long long columns = 5, rows = 4;        // cells; the grid [0, 1] x [0, 0.8] local

// Levels of water in cell (ci, cj) at sample s; cell (0, 0) is dry at first.
int levels(long long ci, long long cj, int s)
{
  const int base = static_cast<int>((ci + 2 * cj) % 4);
  return s == 0 ? base : base + (ci == 0 || ci == 3 ? 2 : 0);
}
double velocity(long long ci, long long cj, int s, int a)
{
  const double v[3] = {0.5 + 0.1 * static_cast<double>(ci), -0.2 * static_cast<double>(cj), 7.0};
  return (s == 1 && cj == 1 ? 3.0 : 1.0) * v[a];
}
double density(long long k)
{
  return rho0 * (1.0 + 0.01 * static_cast<double>(k % 3));
}

struct Particle {
  std::array<double, 3> x{};
  double kind = 0.0, rho = rho0, mass = 1.0;  ///< mass in units of rho0 dx^Dim
  double building = 0.0;                      ///< 1 + the building's index on its particles
  std::array<double, 3> u{};
};

// The particles of sample s, in a global order.
template <int Dim>
std::vector<Particle> particlesOf(int s)
{
  std::vector<Particle> all;
  const long long ny = Dim == 3 ? rows : 1;
  const int perCell = 2;  // columns per cell along each horizontal axis
  for (long long cj = 0; cj < ny; ++cj)
    for (long long ci = 0; ci < columns; ++ci)
      for (int a = 0; a < perCell; ++a)
        for (int b = 0; b < (Dim == 3 ? perCell : 1); ++b)
          for (int k = 0; k < levels(ci, cj, s); ++k) {
            Particle p;
            p.x[0] = (static_cast<double>(ci * perCell + a) + 0.5) * dx;
            if (Dim == 3) p.x[1] = (static_cast<double>(cj * perCell + b) + 0.5) * dx;
            p.x[Dim - 1] = -0.3 + (k + 0.5) * dx;
            p.rho = density(static_cast<long long>(all.size()));
            for (int c = 0; c < Dim; ++c) p.u[c] = velocity(ci, cj, s, c == Dim - 1 ? 2 : c);
            all.push_back(p);
          }
  // Walls under the water, a fast spray particle over the dry cell (4, 0)
  // (of half the mass, so that it stays dry in 2D too), fluid beyond the grid.
  Particle wall;
  wall.kind = 1.0;
  wall.x[Dim - 1] = -0.35;
  wall.x[0] = 0.35;
  all.push_back(wall);
  Particle spray;
  spray.x[0] = 0.85;
  spray.mass = 0.5;
  if (Dim == 3) spray.x[1] = 0.05;
  spray.x[Dim - 1] = 2.0;
  spray.u[0] = 50.0;
  all.push_back(spray);
  // A building's wall particles in cell (3, 1) (cell 3 in 2D), and another's outside the grid.
  for (int k = 0; k < 3; ++k) {
    Particle house;
    house.kind = 1.0;
    house.building = 1.0 + k % 2;
    house.x[0] = k == 2 ? 1.5 : 0.65;
    if (Dim == 3) house.x[1] = 0.25;
    house.x[Dim - 1] = 0.1 * k;
    all.push_back(house);
  }
  Particle beyond;
  beyond.x[0] = 1.05;
  beyond.x[Dim - 1] = -0.25;
  all.push_back(beyond);
  return all;
}

// Particles k with k % size == rank of the given list.
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> particleSet(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                              const std::vector<Particle>& all)
{
  std::vector<GlobalId> ids;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (static_cast<int>(k % comm->getSize()) == comm->getRank()) ids.push_back(static_cast<GlobalId>(k));
  auto set = std::make_unique<ParticleSet<Dim>>(comm, ids);
  for (const auto* f : {&fields::mass, &fields::density, &fields::building}) set->addField(*f);
  set->addField(fields::velocity, Dim);
  FieldView x = set->field(fields::position), kind = set->field(fields::kind), m = set->field(fields::mass),
            rho = set->field(fields::density), u = set->field(fields::velocity);
  for (int i = 0; i < set->numOwned(); ++i) {
    const Particle& p = all[static_cast<std::size_t>(ids[static_cast<std::size_t>(i)])];
    for (int a = 0; a < Dim; ++a) {
      x(i, a) = p.x[a];
      u(i, a) = p.u[a];
    }
    kind(i) = p.kind;
    m(i) = p.mass * rho0 * std::pow(dx, Dim);
    rho(i) = p.rho;
    set->field(fields::building)(i) = p.building;
  }
  return set;
}

template <int Dim>
InundationMaps<Dim> sampledMaps(const Teuchos::RCP<const Teuchos::Comm<int>>& comm)
{
  InundationMapSettings s;
  s.cell = cell;
  s.hasExtent = true;
  s.lower = {offset[0], offset[1]};
  s.upper = {offset[0] + 1.0, offset[1] + 0.8};
  s.geoTiff = geoTiffMapsAvailable();
  InundationMaps<Dim> maps(comm, s, offset, {0.0, 0.0}, {0.0, 0.0}, dx, rho0);
  for (int sample = 0; sample < 2; ++sample) maps.sample(*particleSet<Dim>(comm, particlesOf<Dim>(sample)), sample);
  return maps;
}

// The expected maps of cell (ci, cj), from the particles.
struct Expected {
  double depth[2] = {0.0, 0.0}, speed[2] = {0.0, 0.0};
};
template <int Dim>
Expected expectedAt(long long ci, long long cj)
{
  Expected e;
  const double area = std::pow(cell, Dim - 1);
  for (int s = 0; s < 2; ++s) {
    for (const Particle& p : particlesOf<Dim>(s)) {
      const bool here = p.kind == 0.0 && std::floor(p.x[0] / cell) == static_cast<double>(ci) &&
                        (Dim == 2 || std::floor(p.x[1] / cell) == static_cast<double>(cj)) && p.x[0] < 1.0;
      if (here) e.depth[s] += p.mass * std::pow(dx, Dim) / area;  // m / rho0, whatever p.rho
    }
    double u2 = 0.0;
    for (int a = 0; a + 1 < Dim; ++a) u2 += velocity(ci, cj, s, a) * velocity(ci, cj, s, a);
    e.speed[s] = e.depth[s] > 0.5 * dx ? std::sqrt(u2) : 0.0;
  }
  return e;
}

template <int Dim>
void checkMaps(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const InundationMaps<Dim> maps = sampledMaps<Dim>(comm);
  const MapRaster& g = maps.grid();
  TEST_EQUALITY(g.columns, columns);
  TEST_EQUALITY(g.rows, Dim == 3 ? rows : 1);
  TEST_EQUALITY(maps.samples(), 2);
  long long rowsHere = g.localRows, allRows = 0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, 1, &rowsHere, &allRows);
  TEST_EQUALITY(allRows, g.rows);

  int wrong = 0, wet = 0, arrived = 0, flooded = 0;
  const auto inundated = maps.inundated();
  for (long long r = 0; r < g.localRows; ++r)
    for (long long ci = 0; ci < columns; ++ci) {
      const long long cj = g.firstRow + r;
      const std::size_t c = static_cast<std::size_t>(r * columns + ci);
      const Expected e = expectedAt<Dim>(ci, cj);
      const double h = std::max(e.depth[0], e.depth[1]);
      const double speed = std::max(e.speed[0], e.speed[1]);
      double flux = 0.0;
      for (int s = 0; s < 2; ++s) flux = std::max(flux, e.speed[s] > 0.0 ? e.depth[s] * e.speed[s] * e.speed[s] : 0.0);
      const double arrival = e.depth[0] > 0.5 * dx ? 0.0 : e.depth[1] > 0.5 * dx ? 1.0 : NAN;
      const bool flood = !(e.depth[0] > 0.5 * dx) && e.depth[1] > 0.5 * dx;
      auto off = [](double got, double want) { return std::abs(got - want) > 1e-9 * std::max(1.0, std::abs(want)); };
      const bool bad = off(maps.maxDepth()[c], h) || off(maps.maxSpeed()[c], speed) ||
                       off(maps.maxMomentumFlux()[c], flux) ||
                       (std::isnan(arrival) ? !std::isnan(maps.arrivalTime()[c]) : maps.arrivalTime()[c] != arrival) ||
                       inundated[c] != (flood ? 1.0 : 0.0) || off(maps.initialDepth()[c], e.depth[0]);
      if (bad && wrong < 5)
        out << "cell (" << ci << ", " << cj << "): depth " << maps.maxDepth()[c] << " vs " << h << ", speed "
            << maps.maxSpeed()[c] << " vs " << speed << ", flux " << maps.maxMomentumFlux()[c] << " vs " << flux
            << ", arrival " << maps.arrivalTime()[c] << " vs " << arrival << ", inundated " << inundated[c] << " vs "
            << flood << ", initial depth " << maps.initialDepth()[c] << " vs " << e.depth[0] << "\n";
      wrong += bad;
      wet += h > 0.5 * dx;
      arrived += arrival == 1.0;
      flooded += flood;
    }
  // Buildings mark their cells (for the picture): cell (3, 1) only.
  for (long long r = 0; r < g.localRows; ++r)
    for (long long ci = 0; ci < columns; ++ci) {
      const bool house = ci == 3 && g.firstRow + r == (Dim == 3 ? 1 : 0);
      wrong += maps.buildingCells()[static_cast<std::size_t>(r * columns + ci)] != (house ? 1 : 0);
    }
  int counts[4] = {wrong, wet, arrived, flooded}, sums[4] = {0, 0, 0, 0};
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, 4, counts, sums);
  out << sums[1] << " wet cells, " << sums[2] << " wetted at the second sample, " << sums[3] << " inundated\n";
  TEST_EQUALITY_CONST(sums[0], 0);
  TEST_COMPARE(sums[1], >, 0);
  TEST_COMPARE(sums[3], >, 0);

  // The same to the bit as one rank alone.
  const InundationMaps<Dim> serial = sampledMaps<Dim>(comm->split(comm->getRank(), 0));
  int differ = 0;
  for (std::size_t c = 0; c < maps.maxDepth().size(); ++c) {
    const std::size_t s = static_cast<std::size_t>(g.firstRow * columns) + c;
    differ += maps.maxDepth()[c] != serial.maxDepth()[s] || maps.maxSpeed()[c] != serial.maxSpeed()[s] ||
              maps.maxMomentumFlux()[c] != serial.maxMomentumFlux()[s] ||
              maps.initialDepth()[c] != serial.initialDepth()[s];
  }
  TEST_EQUALITY_CONST(differ, 0);
}

template <int Dim>
void checkFiles(Teuchos::FancyOStream& out, bool& success)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::string dir = "maps_" + std::to_string(Dim) + "d_np" + std::to_string(comm->getSize());
  if (comm->getRank() == 0) std::filesystem::create_directories(dir);
  comm->barrier();
  const InundationMaps<Dim> maps = sampledMaps<Dim>(comm);
  maps.write(dir, 1.0);
  maps.writeState(dir, 1.0);
  // Every rank reads the whole small file back and checks its own rows.
  std::ifstream asc(dir + "/max_depth.asc");
  std::string key;
  double value = 0.0;
  std::vector<std::pair<std::string, double>> header;
  for (int k = 0; k < 6 && asc >> key >> value; ++k) header.emplace_back(key, value);
  TEST_EQUALITY(header.size(), 6u);
  if (header.size() == 6u) {
    TEST_EQUALITY(header[0].second, static_cast<double>(columns));
    TEST_EQUALITY(header[1].second, static_cast<double>(Dim == 3 ? rows : 1));
    TEST_EQUALITY(header[2].first, "xllcorner");
    TEST_FLOATING_EQUALITY(header[2].second, offset[0], 1e-14);
    TEST_FLOATING_EQUALITY(header[4].second, cell, 1e-14);
  }
  const MapRaster& g = maps.grid();
  std::vector<double> text(static_cast<std::size_t>(g.rows * columns));
  for (double& v : text) asc >> v;
  TEST_ASSERT(!asc.fail());
  int wrong = 0;
  for (long long r = 0; r < g.localRows; ++r)
    for (long long c = 0; c < columns; ++c) {
      const double fileValue = text[static_cast<std::size_t>((g.rows - 1 - (g.firstRow + r)) * columns + c)];
      wrong += std::abs(fileValue - maps.maxDepth()[static_cast<std::size_t>(r * columns + c)]) > 1e-6;
    }
  TEST_EQUALITY_CONST(wrong, 0);
  std::ifstream arrival(dir + "/arrival_time.asc");
  std::stringstream all;
  all << arrival.rdbuf();
  TEST_ASSERT(all.str().find("-9999") != std::string::npos);  // the cell never wet

#ifdef NAMI_TEST_READS_GEOTIFF
  GDALAllRegister();
  GDALDataset* tif = static_cast<GDALDataset*>(GDALOpen((dir + "/max_speed.tif").c_str(), GA_ReadOnly));
  TEST_ASSERT(tif != nullptr);
  if (tif) {
    std::vector<float> pixels(static_cast<std::size_t>(g.rows * columns));
    TEST_EQUALITY(tif->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, static_cast<int>(columns), static_cast<int>(g.rows),
                                                  pixels.data(), static_cast<int>(columns), static_cast<int>(g.rows),
                                                  GDT_Float32, 0, 0, nullptr),
                  CE_None);
    double t[6];
    tif->GetGeoTransform(t);
    TEST_FLOATING_EQUALITY(t[3], (Dim == 3 ? offset[1] : 0.0) + static_cast<double>(g.rows) * cell, 1e-12);
    int wrongPixels = 0;
    for (long long r = 0; r < g.localRows; ++r)
      for (long long c = 0; c < columns; ++c)
        wrongPixels += std::abs(pixels[static_cast<std::size_t>((g.rows - 1 - (g.firstRow + r)) * columns + c)] -
                                maps.maxSpeed()[static_cast<std::size_t>(r * columns + c)]) > 1e-5;
    TEST_EQUALITY_CONST(wrongPixels, 0);
    GDALClose(tif);
  }
#endif

  // The state file gives the envelopes back to a restarted run at its time, not at another.
  InundationMapSettings s;
  s.cell = cell;
  s.hasExtent = true;
  s.lower = {offset[0], offset[1]};
  s.upper = {offset[0] + 1.0, offset[1] + 0.8};
  InundationMaps<Dim> restarted(comm, s, offset, {0.0, 0.0}, {0.0, 0.0}, dx, rho0);
  TEST_ASSERT(!restarted.resume(dir, 0.5));
  TEST_ASSERT(restarted.resume(dir, 1.0));
  TEST_ASSERT(restarted.maxDepth() == maps.maxDepth());
  TEST_ASSERT(restarted.maxSpeed() == maps.maxSpeed());
  TEST_ASSERT(restarted.initialDepth() == maps.initialDepth());
  TEST_ASSERT(restarted.inundated() == maps.inundated());
  TEST_ASSERT(std::filesystem::exists(dir + "/inundation.xmf"));
  // The grid's origin and spacing in double precision, said outright: an XML
  // DataItem is read as 4-byte floats otherwise, which shifts a grid at
  // projected coordinates (ParaView's Xdmf3 reader put an origin at 512000.02
  // on 512000.03125).
  {
    std::ifstream xmf(dir + "/inundation.xmf");
    const std::string text((std::istreambuf_iterator<char>(xmf)), std::istreambuf_iterator<char>());
    const auto geometry = text.substr(text.find("<Geometry"), text.find("</Geometry>") - text.find("<Geometry"));
    std::size_t items = 0, doubles = 0;
    for (auto at = geometry.find("<DataItem"); at != std::string::npos; at = geometry.find("<DataItem", at + 1)) {
      ++items;
      const auto tag = geometry.substr(at, geometry.find('>', at) - at);
      doubles +=
          tag.find("NumberType=\"Float\"") != std::string::npos && tag.find("Precision=\"8\"") != std::string::npos;
    }
    TEST_EQUALITY(items, 2u);
    TEST_EQUALITY(doubles, 2u);
  }
  // The picture: a PNG whose header says RGB, 8 bits.
  std::ifstream png(dir + "/max_depth.png", std::ios::binary);
  unsigned char head[26] = {};
  png.read(reinterpret_cast<char*>(head), sizeof head);
  TEST_ASSERT(png.good() && head[0] == 0x89 && head[1] == 'P' && head[12] == 'I' && head[15] == 'R');
  TEST_EQUALITY(static_cast<int>(head[24]), 8);
  TEST_EQUALITY(static_cast<int>(head[25]), 2);
}
}  // namespace

TEUCHOS_UNIT_TEST(InundationMaps, EnvelopesOfTheParticles3D)
{
  checkMaps<3>(out, success);
}

TEUCHOS_UNIT_TEST(InundationMaps, EnvelopesOfTheParticles2D)
{
  checkMaps<2>(out, success);
}

TEUCHOS_UNIT_TEST(InundationMaps, FilesHoldTheMaps3D)
{
  checkFiles<3>(out, success);
}

TEUCHOS_UNIT_TEST(InundationMaps, FilesHoldTheMaps2D)
{
  checkFiles<2>(out, success);
}
