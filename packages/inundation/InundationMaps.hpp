#pragma once
// Inundation maps: the envelopes a tsunami engineer reads from a run, on a
// user grid of square cells over the horizontal plane (one row along x in
// 2D). At each sample, in every cell:
//
//   depth  h = sum_f V_f / A      the volume V_f = m_f / rho0 of the fluid
//                                 particles whose horizontal position lies in
//                                 the cell, over the cell's area A (its length
//                                 in 2D): the water column's mean depth,
//                                 whatever the bed, the buildings or the spray.
//                                 The reference density, not the particle's:
//                                 the water is incompressible, and a summation
//                                 density falls short near the free surface;
//   velocity U = sum_f m_f u_f / sum_f m_f   its horizontal components: the
//                                 depth-averaged horizontal velocity;
//   momentum flux M = h |U|^2.
//
// The maps are the maxima over the samples of h, of |U| and of M (the last
// two where the cell is wet, h > Wet Depth), the arrival time (the first
// sample with h > Wet Depth; NaN, NODATA in the files, where none), and the
// inundated mask (1 where a cell dry at the first sample was wet later).
//
// Nothing is gathered: each rank bins its own particles, the sums of a cell
// go to the rank holding the cell's row (rows are shared out in blocks, as
// io/MapRasterWriter.hpp writes them), and only that rank holds the cell's
// envelope. The sums are taken in fixed point (integers in units of 2^-32
// dx^Dim, 2^-32 of the reference mass rho0 dx^Dim and 2^-32 m/s of it), so that
// the maps are the same to the bit at any rank count.
#include <array>
#include <string>
#include <vector>

#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include "core/ParticleSet.hpp"
#include "io/MapRasterWriter.hpp"

namespace nami {

struct InundationMapSettings {
  double cell = 0.0;  ///< 0: no maps
  bool hasExtent = false;
  std::array<double, 2> lower{}, upper{};  ///< the files' coordinates (a terrain's raster coordinates)
  double interval = 0.0;                   ///< between samples (s); 0: every step
  double wetDepth = 0.0;                   ///< 0: half a particle spacing
  bool esriAscii = true;
  bool geoTiff = false;
};

/// Declares the "Inundation Maps" sublist of Output.
void declareInundationMapParameters(Teuchos::ParameterList& output, int dim);

/// The settings of a validated "Inundation Maps" sublist; throws InputError
/// naming the parameter for corners of the wrong length or not increasing,
/// and GeoTIFF asked of a build without GDAL.
InundationMapSettings inundationMapsFromParameters(const Teuchos::ParameterList& maps, int dim);

/// Throws InputError naming the parameter for maps (cell > 0) whose Cell
/// Size is below the particle spacing dx, whose corners are left to default
/// in a scene without terrain (only a terrain has a footprint to default
/// to), or whose given extent is less than half a cell on an axis. The
/// preflight (and --dry-run) calls it before anything is built.
void requireInundationMapGrid(const InundationMapSettings& settings, double dx, bool terrain, int dim);

template <int Dim>
class InundationMaps {
 public:
  /// `offset`: the files' coordinates of the scene's local origin (a
  /// terrain's horizontal Offset); `lower`/`upper`: the extent used when the
  /// settings give none (local). Throws InputError naming
  /// 'Nami/Output/Inundation Maps/Cell Size' for cells smaller than dx, and
  /// the corners for an extent not a cell wide. Collective.
  InundationMaps(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const InundationMapSettings& settings,
                 const std::array<double, 2>& offset, const std::array<double, 2>& lower,
                 const std::array<double, 2>& upper, double dx, double rho0);

  /// Samples when one is due at `time` (the first call always). Collective;
  /// reads the owned rows of position, kind, mass and velocity.
  void sample(const ParticleSet<Dim>& particles, double time);

  /// Collective: inundation.h5 and inundation.xmf (every map and the first
  /// sample's depth), the .asc / .tif file of each map the settings ask for,
  /// and max_depth.png, the picture (inundation/DepthPicture.hpp).
  void write(const std::string& directory, double time) const;
  /// Collective: the envelopes as they stand, for a restart, in
  /// `directory`/inundation_state.h5 (written beside each checkpoint).
  void writeState(const std::string& directory, double time) const;
  /// Collective: takes the envelopes of `directory`/inundation_state.h5 back
  /// when it holds this grid at `time` (a restart from the checkpoint written
  /// with it); false, and the envelopes start afresh, otherwise.
  bool resume(const std::string& directory, double time);
  /// File names write() makes, relative to the directory.
  std::vector<std::string> files() const;

  /// The grid (the files' coordinates) and this rank's rows of it.
  const MapRaster& grid() const { return grid_; }
  /// This rank's cells (its rows, row-major, south first).
  const std::vector<double>& maxDepth() const { return maxDepth_; }
  const std::vector<double>& maxSpeed() const { return maxSpeed_; }
  const std::vector<double>& maxMomentumFlux() const { return maxFlux_; }
  const std::vector<double>& arrivalTime() const { return arrival_; }
  const std::vector<double>& initialDepth() const { return initialDepth_; }
  const std::vector<char>& buildingCells() const { return building_; }
  std::vector<double> inundated() const;
  double wetDepth() const { return wetDepth_; }
  int samples() const { return samples_; }

 private:
  std::vector<MapLayer> layers() const;

  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  InundationMapSettings settings_;
  MapRaster grid_;
  std::array<double, 2> localLower_{};  ///< the grid's lower corner, local coordinates
  double dx_, rho0_, wetDepth_;
  double nextSample_ = 0.0;
  int samples_ = 0;
  std::vector<double> maxDepth_, maxSpeed_, maxFlux_, arrival_, initialDepth_;
  std::vector<char> building_;  ///< 1 where a building's particle stands, for the picture
  bool buildingsFound_ = false;

  void findBuildings(const ParticleSet<Dim>& particles);
};

}  // namespace nami
