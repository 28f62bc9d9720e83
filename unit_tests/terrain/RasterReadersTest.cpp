// The raster readers return the values of the file, node by node, in the
// window asked for: ESRI ASCII (header keys in any order and case, corner or
// centre registration, NODATA), XYZ text (rows shuffled, a header line), and
// GDAL (the same .asc through GDAL's own driver, and a GeoTIFF of the grid
// written with GDAL's API, north-up and south-up) agree with the function the
// test wrote, and bilinear interpolation reproduces it exactly between nodes
// (it is bilinear). Each rank reads its own window. Malformed files are
// refused with the line named.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "terrain/RasterError.hpp"
#include "terrain/RasterFile.hpp"

#ifdef NAMI_TEST_WRITES_GEOTIFF
#include <gdal.h>
#endif

namespace {
using namespace nami;

// A bilinear function: bilinear interpolation between any nodes is exact.
double f(double x, double y)
{
  return 0.3 + 0.1 * x - 0.05 * y + 0.02 * x * y;
}

constexpr int columns = 7, rows = 5;
constexpr double gx0 = 100.0, gy0 = -20.0, cell = 0.5;  // the south-west node's centre

// The files this rank wrote, removed at exit.
struct ScratchFiles {
  std::vector<std::string> paths;
  ~ScratchFiles()
  {
    for (const auto& p : paths) std::remove(p.c_str());
  }
} scratchFiles;

// A file of this rank's own.
std::string writeFile(const std::string& name, const std::string& text)
{
  const std::string path =
      "terrain_test_" + std::to_string(Teuchos::DefaultComm<int>::getComm()->getRank()) + "_" + name;
  std::ofstream(path) << text;
  scratchFiles.paths.push_back(path);
  return path;
}

// The grid as an ESRI ASCII file, corner registration, header in mixed order
// and case; nodes listed in `nodata` hold -9999.
std::string esriText(bool corner, int nodataI = -1, int nodataJ = -1)
{
  std::string t = "NCOLS " + std::to_string(columns) + "\nnrows " + std::to_string(rows) + "\ncellsize 0.5\n";
  t += corner ? "XllCorner " + std::to_string(gx0 - 0.5 * cell) + "\nyllcorner " + std::to_string(gy0 - 0.5 * cell)
              : "xllcenter " + std::to_string(gx0) + "\nYLLCENTER " + std::to_string(gy0);
  t += "\nnodata_value -9999\n";
  char number[64];
  for (int j = rows - 1; j >= 0; --j) {  // north first
    for (int i = 0; i < columns; ++i) {
      const double v = (i == nodataI && j == nodataJ) ? -9999.0 : f(gx0 + i * cell, gy0 + j * cell);
      std::snprintf(number, sizeof number, "%s%.17g", i ? " " : "", v);
      t += number;
    }
    t += "\n";
  }
  return t;
}

// This rank's window: different ranks read different parts of the grid.
IndexWindow rankWindow()
{
  const int rank = Teuchos::DefaultComm<int>::getComm()->getRank();
  IndexWindow w;
  w.column0 = rank % 3;
  w.row0 = rank % 2;
  w.columns = columns - w.column0 - 1;
  w.rows = rows - w.row0 - 1;
  return w;
}

// `tolerance`: 1e-12 for the native readers (the values are written with 17
// digits); GDAL's AAIGrid driver reads decimals as Float32, 6e-8 relative of
// |f| < 40 here, so 5e-6 for it.
void checkGrid(const RasterFile& file, Teuchos::FancyOStream& out, bool& success, double tolerance = 1e-12)
{
  const RasterGeometry& g = file.geometry();
  TEST_EQUALITY(g.columns, columns);
  TEST_EQUALITY(g.rows, rows);
  TEST_FLOATING_EQUALITY(g.x0, gx0, 1e-12);
  TEST_FLOATING_EQUALITY(g.y0, gy0, 1e-12);
  TEST_FLOATING_EQUALITY(g.dx, cell, 1e-12);
  TEST_FLOATING_EQUALITY(g.dy, cell, 1e-12);
  const IndexWindow w = rankWindow();
  const RasterWindow r = file.read(w);
  TEST_EQUALITY(static_cast<long long>(r.values.size()), w.columns * w.rows);
  double worst = 0.0;
  for (long long j = w.row0; j < w.row0 + w.rows; ++j)
    for (long long i = w.column0; i < w.column0 + w.columns; ++i)
      worst = std::max(worst, std::abs(r.at(i, j) - f(g.x(i), g.y(j))));
  // Between nodes: bilinear reproduces the bilinear f to rounding.
  for (double s : {0.1, 0.37, 0.5, 0.93}) {
    const double x = g.x(w.column0) + s * (w.columns - 1) * cell, y = g.y(w.row0) + (1.0 - s) * (w.rows - 1) * cell;
    worst = std::max(worst, std::abs(r.bilinear(x, y) - f(x, y)));
  }
  out << "largest difference from f: " << worst << "\n";
  TEST_COMPARE(worst, <, tolerance);
}

#ifdef NAMI_TEST_WRITES_GEOTIFF
// The grid as a Float64 GeoTIFF: north-up (the usual negative y pixel size)
// or south-up (positive, rows south first), corner registration.
std::string writeGeoTiff(const std::string& name, bool northUp)
{
  const std::string path = writeFile(name, "");
  GDALAllRegister();
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  GDALDatasetH ds = GDALCreate(driver, path.c_str(), columns, rows, 1, GDT_Float64, nullptr);
  const double west = gx0 - 0.5 * cell, north = gy0 + (rows - 0.5) * cell, south = gy0 - 0.5 * cell;
  double transform[6] = {west, cell, 0.0, northUp ? north : south, 0.0, northUp ? -cell : cell};
  GDALSetGeoTransform(ds, transform);
  std::vector<double> values(columns * rows);
  for (int line = 0; line < rows; ++line) {
    const int j = northUp ? rows - 1 - line : line;  // the grid row of this file line
    for (int i = 0; i < columns; ++i) values[line * columns + i] = f(gx0 + i * cell, gy0 + j * cell);
  }
  const CPLErr written = GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Write, 0, 0, columns, rows, values.data(), columns,
                                      rows, GDT_Float64, 0, 0);
  GDALClose(ds);
  if (written != CE_None) throw std::runtime_error("could not write " + path);
  return path;
}
#endif

template <class Action>
std::string errorOf(Action action)
{
  try {
    action();
  } catch (const RasterError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEUCHOS_UNIT_TEST(RasterReaders, EsriAsciiCornerAndCentre)
{
  checkGrid(RasterFile(writeFile("corner.asc", esriText(true)), rasterFormatFor("corner.asc", "Auto")), out, success);
  checkGrid(RasterFile(writeFile("centre.asc", esriText(false)), RasterFormat::EsriAscii), out, success);
}

TEUCHOS_UNIT_TEST(RasterReaders, EsriAsciiNodataIsNaN)
{
  const RasterFile file(writeFile("nodata.asc", esriText(true, 3, 2)), RasterFormat::EsriAscii);
  const RasterWindow r = file.read({0, 0, columns, rows});
  TEST_ASSERT(std::isnan(r.at(3, 2)));
  TEST_ASSERT(std::isnan(r.bilinear(gx0 + 3.2 * cell, gy0 + 2.5 * cell)));  // the node takes part
  TEST_ASSERT(!std::isnan(r.bilinear(gx0 + 1.5 * cell, gy0 + 0.5 * cell)));
  TEST_FLOATING_EQUALITY(r.at(2, 2), f(gx0 + 2 * cell, gy0 + 2 * cell), 1e-14);
}

TEUCHOS_UNIT_TEST(RasterReaders, XyzShuffledWithHeader)
{
  std::string t = "x y z\n";
  char line[128];
  for (int k = 0; k < columns * rows; ++k) {
    const int n = (k * 17) % (columns * rows);  // 17 is prime to 35: every node once, shuffled
    const int i = n % columns, j = n / columns;
    std::snprintf(line, sizeof line, "%.17g, %.17g, %.17g\n", gx0 + i * cell, gy0 + j * cell,
                  f(gx0 + i * cell, gy0 + j * cell));
    t += line;
  }
  checkGrid(RasterFile(writeFile("grid.xyz", t), rasterFormatFor("grid.xyz", "Auto")), out, success);
}

TEUCHOS_UNIT_TEST(RasterReaders, GdalReadsTheSameGrid)
{
  if (!gdalAvailable()) {
    out << "built without GDAL: the format must be refused\n";
    TEST_ASSERT(errorOf([] { RasterFile("any.tif", RasterFormat::Gdal); }).find("needs GDAL") != std::string::npos);
    return;
  }
  // GDAL's own ESRI ASCII driver (AAIGrid): rows north first, flipped by the reader.
  checkGrid(RasterFile(writeFile("gdal.asc", esriText(true)), rasterFormatFor("x.asc", "GDAL")), out, success, 5e-6);
#ifdef NAMI_TEST_WRITES_GEOTIFF
  // GeoTIFF, the format GDAL is there for: Float64, so to rounding.
  out << "GeoTIFF, north-up:\n";
  checkGrid(RasterFile(writeGeoTiff("north_up.tif", true), rasterFormatFor("north_up.tif", "Auto")), out, success);
  out << "GeoTIFF, south-up:\n";
  checkGrid(RasterFile(writeGeoTiff("south_up.tif", false), RasterFormat::Gdal), out, success);
#endif
  const RasterFile file(writeFile("gdal_nodata.asc", esriText(true, 3, 2)), RasterFormat::Gdal);
  TEST_ASSERT(std::isnan(file.read({0, 0, columns, rows}).at(3, 2)));
  TEST_ASSERT(errorOf([] { RasterFile("no_such_raster.tif", RasterFormat::Gdal); }).find("GDAL cannot open") !=
              std::string::npos);
}

TEUCHOS_UNIT_TEST(RasterReaders, CoveringWindow)
{
  RasterGeometry g;
  g.columns = 10;
  g.rows = 8;
  g.x0 = 1.0;
  g.y0 = 2.0;
  g.dx = g.dy = 0.5;
  // x in [1.7, 2.0]: nodes 1 (1.5) to 2 (2.0); y in [2.0, 2.6]: nodes 0 to 2.
  const IndexWindow w = coveringWindow(g, 1.7, 2.0, 2.0, 2.6);
  TEST_EQUALITY(w.column0, 1);
  TEST_EQUALITY(w.columns, 2);
  TEST_EQUALITY(w.row0, 0);
  TEST_EQUALITY(w.rows, 3);
  const IndexWindow clamped = coveringWindow(g, -5.0, 100.0, 2.1, 2.1);
  TEST_EQUALITY(clamped.column0, 0);
  TEST_EQUALITY(clamped.columns, 10);
  TEST_EQUALITY(clamped.rows, 2);
  TEST_ASSERT(rasterContains(g, 1.0, 5.5, 2.0, 5.5));
  TEST_ASSERT(!rasterContains(g, 0.9, 5.5, 2.0, 5.5));
}

TEUCHOS_UNIT_TEST(RasterReaders, MalformedFilesNameTheLine)
{
  std::string bad = esriText(true);
  // Line 8 is the second data row (6 header lines): spoil its third value.
  std::size_t at = 0;
  for (int line = 1; line < 8; ++line) at = bad.find('\n', at) + 1;
  const std::size_t third = bad.find(' ', bad.find(' ', at) + 1) + 1;
  bad.replace(third, bad.find(' ', third) - third, "0.x1");
  const std::string badPath = writeFile("bad_value.asc", bad);
  const std::string message = errorOf([&] {
    RasterFile(badPath, RasterFormat::EsriAscii).read({0, 0, columns, rows});
  });
  out << message << "\n";
  TEST_ASSERT(message.find("line 8") != std::string::npos &&
              message.find("'0.x1' is not a number") != std::string::npos);

  std::string noSize = esriText(true);
  noSize.replace(noSize.find("cellsize 0.5\n"), 13, "");
  const std::string noSizePath = writeFile("no_cellsize.asc", noSize);
  const std::string noCellsize = errorOf([&] { RasterFile(noSizePath, RasterFormat::EsriAscii); });
  out << noCellsize << "\n";
  TEST_ASSERT(noCellsize.find("'cellsize'") != std::string::npos);

  std::string shortFile = esriText(true);
  shortFile.resize(shortFile.rfind('\n', shortFile.size() - 2) + 1);  // the last (southern) row dropped
  const std::string shortPath = writeFile("short.asc", shortFile);
  const std::string truncated = errorOf([&] { RasterFile(shortPath, RasterFormat::EsriAscii).read({0, 0, 2, 1}); });
  out << truncated << "\n";
  TEST_ASSERT(truncated.find("ends after 28 values") != std::string::npos);

  const std::string missing = errorOf([] { RasterFile("no_such_raster.asc", RasterFormat::EsriAscii); });
  TEST_ASSERT(missing.find("cannot open 'no_such_raster.asc'") != std::string::npos);

  const std::string gap = writeFile("gap.xyz", "0 0 1\n1 0 1\n0 1 1\n");  // (1, 1) missing
  const std::string incomplete = errorOf([&] { RasterFile(gap, RasterFormat::Xyz); });
  out << incomplete << "\n";
  TEST_ASSERT(incomplete.find("3 rows") != std::string::npos && incomplete.find("2 x 2 nodes") != std::string::npos);
  const std::string twice = writeFile("twice.xyz", "0 0 1\n1 0 1\n0 1 1\n0 0 2\n");
  const std::string duplicate = errorOf([&] { RasterFile(twice, RasterFormat::Xyz).read({0, 0, 2, 2}); });
  out << duplicate << "\n";
  TEST_ASSERT(duplicate.find("line 4") != std::string::npos && duplicate.find("again") != std::string::npos);
  const std::string offGrid = writeFile("off.xyz", "0 0 1\n1 0 1\n2 0 1\n0 1 1\n1.3 1 1\n2 1 1\n");
  const std::string off = errorOf([&] { RasterFile(offGrid, RasterFormat::Xyz).read({0, 0, 2, 2}); });
  out << off << "\n";
  TEST_ASSERT(off.find("line 5") != std::string::npos && off.find("off the grid") != std::string::npos);
  const std::string words = writeFile("words.xyz", "x y z\n0 0 1\n1 0 one\n");
  const std::string notNumber = errorOf([&] { RasterFile(words, RasterFormat::Xyz); });
  TEST_ASSERT(notNumber.find("line 3") != std::string::npos && notNumber.find("'one'") != std::string::npos);
}
