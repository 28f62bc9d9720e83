#include "io/MapRasterWriter.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/AgreedError.hpp"
#include "io/detail/Hdf5.hpp"

namespace nami {

namespace {
// Renames tmp over path on rank 0; every rank returns once it is in place, or throws.
void publish(const std::string& tmp, const std::string& path, MPI_Comm comm)
{
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string error;
  if (rank == 0) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) error = "cannot rename '" + tmp + "' to '" + path + "': " + ec.message();
  }
  error = agreedError(comm, error);
  if (!error.empty()) throw std::runtime_error(error);
}

detail::RowBlock blockOf(const MapRaster& g, MPI_Comm comm)
{
  detail::RowBlock b;
  b.offset = static_cast<hsize_t>(g.firstRow);
  b.count = static_cast<hsize_t>(g.localRows);
  b.total = static_cast<hsize_t>(g.rows);
  b.comm = comm;
  return b;
}

std::string number(double x, const char* format)
{
  char text[40];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

// The XDMF index of the maps: a 3DCoRectMesh of rows x columns nodes on the
// cell centres (z, y, x order), one attribute per layer.
std::string xdmfText(const std::string& h5Name, const MapRaster& g, const std::vector<MapLayer>& layers, double time)
{
  const std::string dims = "1 " + std::to_string(g.rows) + " " + std::to_string(g.columns);
  std::string t = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"inundation\">\n";
  t += "   <Time Value=\"" + number(time, "%.17g") + "\"/>\n";
  t += "   <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" + dims + "\"/>\n";
  // Double precision said outright: XDMF reads an XML DataItem as 4-byte
  // floats by default, which at projected coordinates (eastings of 5e5 m)
  // moves the grid by up to 0.03 m, and more for northings.
  t += "   <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n";
  t += "    <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"3\">0 " +
       number(g.y0 + 0.5 * g.cell, "%.17g") + " " + number(g.x0 + 0.5 * g.cell, "%.17g") + "</DataItem>\n";
  t += "    <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"3\">1 " +
       number(g.cell, "%.17g") + " " + number(g.cell, "%.17g") + "</DataItem>\n   </Geometry>\n";
  for (const MapLayer& l : layers)
    t += "   <Attribute Name=\"" + l.name +
         "\" AttributeType=\"Scalar\" Center=\"Node\">\n    <DataItem Format=\"HDF\" "
         "NumberType=\"Float\" Precision=\"8\" Dimensions=\"" +
         std::to_string(g.rows) + " " + std::to_string(g.columns) + "\">" + h5Name + ":/" + l.name +
         "</DataItem>\n   </Attribute>\n";
  return t + "  </Grid>\n </Domain>\n</Xdmf>\n";
}
}  // namespace

MapRaster shareMapRows(MapRaster grid, MPI_Comm comm)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  grid.firstRow = grid.rows * rank / size;
  grid.localRows = grid.rows * (rank + 1) / size - grid.firstRow;
  return grid;
}

void writeMapsHdf5(const std::string& h5Path, const std::string& xmfPath, const MapRaster& grid,
                   const std::vector<MapLayer>& layers, double time, MPI_Comm comm)
{
  detail::Hdf5Quiet quiet;
  const std::string tmp = h5Path + ".tmp";
  const detail::RowBlock block = blockOf(grid, comm);
  detail::writeParallelFile(tmp, comm, [&](hid_t file) {
    detail::writeAttribute(file, "time", time);
    detail::writeAttribute(file, "x0", grid.x0);
    detail::writeAttribute(file, "y0", grid.y0);
    detail::writeAttribute(file, "cell", grid.cell);
    for (const MapLayer& l : layers)
      detail::writeRows(file, l.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, l.values.data(), block,
                        static_cast<hsize_t>(grid.columns));
  });
  publish(tmp, h5Path, comm);
  if (xmfPath.empty()) return;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string error;
  if (rank == 0) {
    const std::string xmfTmp = xmfPath + ".tmp";
    std::ofstream out(xmfTmp);
    out << xdmfText(std::filesystem::path(h5Path).filename().string(), grid, layers, time);
    out.close();
    if (!out) error = "cannot write '" + xmfTmp + "'";
  }
  error = agreedError(comm, error);
  if (!error.empty()) throw std::runtime_error(error);
  publish(xmfPath + ".tmp", xmfPath, comm);
}

bool readMapsHdf5(const std::string& h5Path, const MapRaster& grid, std::vector<MapLayer>& layers, double& time,
                  MPI_Comm comm)
{
  int rank = 0, present = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) present = std::filesystem::exists(h5Path) ? 1 : 0;
  MPI_Bcast(&present, 1, MPI_INT, 0, comm);
  if (!present) return false;
  detail::Hdf5Quiet quiet;
  detail::H5Handle file = detail::openParallelFile(h5Path, comm);
  const hid_t f = file.get();
  const bool same = std::abs(detail::readDoubleAttribute(f, "x0") - grid.x0) <= 1e-9 * grid.cell &&
                    std::abs(detail::readDoubleAttribute(f, "y0") - grid.y0) <= 1e-9 * grid.cell &&
                    std::abs(detail::readDoubleAttribute(f, "cell") - grid.cell) <= 1e-12 * grid.cell;
  if (!same) return false;
  for (MapLayer& l : layers) {
    const auto shape = detail::datasetShape(f, l.name);
    if (shape.size() != 2 || shape[0] != static_cast<hsize_t>(grid.rows) ||
        shape[1] != static_cast<hsize_t>(grid.columns))
      return false;
  }
  time = detail::readDoubleAttribute(f, "time");
  const detail::RowBlock block = blockOf(grid, comm);
  for (MapLayer& l : layers) {
    l.values.assign(static_cast<std::size_t>(grid.localRows * grid.columns), 0.0);
    detail::readRows(f, l.name, H5T_NATIVE_DOUBLE, l.values.data(), block, static_cast<hsize_t>(grid.columns));
  }
  return true;
}

void writeEsriAsciiMap(const std::string& path, const MapRaster& g, const std::vector<double>& values, double nodata,
                       MPI_Comm comm)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::string header = "ncols " + std::to_string(g.columns) + "\nnrows " + std::to_string(g.rows) +
                             "\nxllcorner " + number(g.x0, "%.15g") + "\nyllcorner " + number(g.y0, "%.15g") +
                             "\ncellsize " + number(g.cell, "%.15g") + "\nNODATA_value " + number(nodata, "%.9g") +
                             "\n";
  // This rank's rows, north first.
  std::string text;
  text.reserve(static_cast<std::size_t>(g.localRows * g.columns) * 10);
  for (long long r = g.localRows - 1; r >= 0; --r) {
    for (long long c = 0; c < g.columns; ++c) {
      const double v = values[static_cast<std::size_t>(r * g.columns + c)];
      text += number(std::isnan(v) ? nodata : v, "%.7g");
      text += c + 1 < g.columns ? ' ' : '\n';
    }
  }
  // Northern rows belong to higher ranks and come first.
  long long length = static_cast<long long>(text.size());
  std::vector<long long> lengths(static_cast<std::size_t>(size));
  MPI_Allgather(&length, 1, MPI_LONG_LONG, lengths.data(), 1, MPI_LONG_LONG, comm);
  long long offset = static_cast<long long>(header.size());
  for (int q = size - 1; q > rank; --q) offset += lengths[static_cast<std::size_t>(q)];

  const std::string tmp = path + ".tmp";
  MPI_File file;
  std::string error;
  if (MPI_File_open(comm, tmp.c_str(), MPI_MODE_CREATE | MPI_MODE_WRONLY, MPI_INFO_NULL, &file) != MPI_SUCCESS) {
    error = "cannot create '" + tmp + "'";
  } else {
    bool ok = MPI_File_set_size(file, 0) == MPI_SUCCESS;
    MPI_Status status;
    if (rank == 0)
      ok = ok &&
           MPI_File_write_at(file, 0, header.data(), static_cast<int>(header.size()), MPI_CHAR, &status) == MPI_SUCCESS;
    // Pieces below 2^31 bytes each: a rank's rows of a very large grid go in several writes.
    const long long piece = 1LL << 30;
    for (long long done = 0; done < length && ok; done += piece) {
      const int n = static_cast<int>(std::min(piece, length - done));
      ok = MPI_File_write_at(file, offset + done, text.data() + done, n, MPI_CHAR, &status) == MPI_SUCCESS;
    }
    if (!ok) error = "cannot write '" + tmp + "'";
    if (MPI_File_close(&file) != MPI_SUCCESS && error.empty()) error = "cannot close '" + tmp + "'";
  }
  error = agreedError(comm, error);
  if (!error.empty()) throw std::runtime_error(error);
  publish(tmp, path, comm);
}

}  // namespace nami
