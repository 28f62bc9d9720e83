#pragma once
// Raster maps on a regular grid of cells, each rank holding a block of whole
// rows (rows run south to north), written without gathering them anywhere:
//  - HDF5, one 2D dataset (rows x columns, south row first) per layer with
//    an XDMF index of a 3DCoRectMesh one cell thick, node-centred on the cell
//    centres, which ParaView opens;
//  - ESRI ASCII grid (.asc, north row first as the format wants), the text of
//    each rank's rows written at its offset with MPI-IO;
//  - GeoTIFF, built with GDAL only: rank 0 creates it, then each rank in turn
//    writes its rows (GDAL's drivers are not parallel).
// NaN values are written as NaN in HDF5 and as the NODATA value elsewhere.
#include <string>
#include <vector>

#include <mpi.h>

namespace nami {

struct MapRaster {
  double x0 = 0.0, y0 = 0.0;  ///< lower-left corner of the grid, the coordinates the files carry
  double cell = 1.0;
  long long columns = 1, rows = 1;
  long long firstRow = 0;  ///< this rank's rows [firstRow, firstRow + localRows)
  long long localRows = 0;
};

struct MapLayer {
  std::string name;            ///< dataset and file stem, e.g. "max_depth"
  std::vector<double> values;  ///< this rank's rows, row-major, south row first
};

/// The rows of a grid of `rows` rows that rank r of `size` holds: rows * r / size ..
/// rows * (r + 1) / size.
MapRaster shareMapRows(MapRaster grid, MPI_Comm comm);

/// Collective. Writes `h5Path` (every layer, and the double attribute "time")
/// and, unless it is empty, the XDMF file `xmfPath` naming it relative to its own folder. Throws
/// std::runtime_error on every rank when any rank fails.
void writeMapsHdf5(const std::string& h5Path, const std::string& xmfPath, const MapRaster& grid,
                   const std::vector<MapLayer>& layers, double time, MPI_Comm comm);

/// Collective: reads the layers named in `layers` (their values resized to
/// this rank's rows) and the time; false on every rank when the file is
/// missing or its grid differs (columns, rows, corner, cell size).
bool readMapsHdf5(const std::string& h5Path, const MapRaster& grid, std::vector<MapLayer>& layers, double& time,
                  MPI_Comm comm);

/// Collective. One ESRI ASCII grid (xllcorner, yllcorner, cellsize, NODATA_value).
void writeEsriAsciiMap(const std::string& path, const MapRaster& grid, const std::vector<double>& values, double nodata,
                       MPI_Comm comm);

/// Whether writeGeoTiffMap writes (Nami built with GDAL).
bool geoTiffMapsAvailable();

/// Collective; false (on every rank) when Nami is built without GDAL.
bool writeGeoTiffMap(const std::string& path, const MapRaster& grid, const std::vector<double>& values, double nodata,
                     MPI_Comm comm);

}  // namespace nami
