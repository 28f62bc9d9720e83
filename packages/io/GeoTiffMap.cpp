// writeGeoTiffMap (io/MapRasterWriter.hpp) through GDAL's GTiff driver.
#include <cmath>
#include <filesystem>
#include <stdexcept>

#ifdef NAMI_WITH_GDAL
#include <gdal_priv.h>
#endif

#include "core/AgreedError.hpp"
#include "io/MapRasterWriter.hpp"

namespace nami {

bool geoTiffMapsAvailable()
{
#ifdef NAMI_WITH_GDAL
  return true;
#else
  return false;
#endif
}

#ifdef NAMI_WITH_GDAL
namespace {
struct Closer {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, Closer>;

void agree(MPI_Comm comm, const std::string& error)
{
  const std::string e = agreedError(comm, error);
  if (!e.empty()) throw std::runtime_error(e);
}
}  // namespace

bool writeGeoTiffMap(const std::string& path, const MapRaster& g, const std::vector<double>& values, double nodata,
                     MPI_Comm comm)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  GDALAllRegister();
  const std::string tmp = path + ".tmp";
  std::string error;
  if (rank == 0) {
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    Dataset d(driver ? driver->Create(tmp.c_str(), static_cast<int>(g.columns), static_cast<int>(g.rows), 1,
                                      GDT_Float32, nullptr)
                     : nullptr);
    if (!d) {
      error = "GDAL cannot create '" + tmp + "': " + CPLGetLastErrorMsg();
    } else {
      double transform[6] = {g.x0, g.cell, 0.0, g.y0 + static_cast<double>(g.rows) * g.cell, 0.0, -g.cell};
      d->SetGeoTransform(transform);
      d->GetRasterBand(1)->SetNoDataValue(nodata);
    }
  }
  agree(comm, error);
  // Each rank in turn: GDAL's drivers do not write one file from several processes.
  for (int turn = 0; turn < size; ++turn) {
    if (rank == turn && g.localRows > 0 && error.empty()) {
      Dataset d(static_cast<GDALDataset*>(GDALOpen(tmp.c_str(), GA_Update)));
      std::vector<float> rows(static_cast<std::size_t>(g.localRows * g.columns));
      for (long long r = 0; r < g.localRows; ++r)  // north first
        for (long long c = 0; c < g.columns; ++c) {
          const double v = values[static_cast<std::size_t>((g.localRows - 1 - r) * g.columns + c)];
          rows[static_cast<std::size_t>(r * g.columns + c)] = static_cast<float>(std::isnan(v) ? nodata : v);
        }
      const long long pixelRow = g.rows - g.firstRow - g.localRows;
      if (!d || d->GetRasterBand(1)->RasterIO(GF_Write, 0, static_cast<int>(pixelRow), static_cast<int>(g.columns),
                                              static_cast<int>(g.localRows), rows.data(), static_cast<int>(g.columns),
                                              static_cast<int>(g.localRows), GDT_Float32, 0, 0, nullptr) != CE_None)
        error = "GDAL cannot write rows of '" + tmp + "': " + CPLGetLastErrorMsg();
    }
    MPI_Barrier(comm);
  }
  agree(comm, error);
  if (rank == 0) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) error = "cannot rename '" + tmp + "' to '" + path + "': " + ec.message();
  }
  agree(comm, error);
  return true;
}
#else
bool writeGeoTiffMap(const std::string&, const MapRaster&, const std::vector<double>&, double, MPI_Comm)
{
  return false;
}
#endif

}  // namespace nami
