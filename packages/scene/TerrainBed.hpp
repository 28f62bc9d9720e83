#pragma once
// The bed elevation z_b of a terrain scene as a function of the local
// horizontal position (the first Dim - 1 axes): bilinear between raster
// nodes (3D), linear between the nodes of one raster row or column, or
// between the vertices of the deck's profile (2D). A rank loads only the
// raster window its part of the scene needs.
#include <optional>
#include <string>
#include <vector>

#include "core/Dimension.hpp"
#include "scene/TerrainParameters.hpp"
#include "terrain/RasterFile.hpp"

namespace nami {

template <int Dim>
class TerrainBed {
 public:
  using Horizontal = Point<Dim - 1>;

  /// Opens the raster settings.file (its geometry only) or takes the deck
  /// profile, and fixes the footprint. Throws InputError naming
  /// 'Nami/Scene/Terrain/<fileParameter>' for a file that cannot be read, and
  /// 'Crop Lower'/'Crop Upper' for a crop not inside the raster or profile.
  /// The same class reads the Initial Surface File (fileParameter).
  explicit TerrainBed(const TerrainSettings<Dim>& settings, const std::string& fileParameter = "File");

  /// The footprint (the crop, or the whole raster or profile), local coordinates.
  const Horizontal& lower() const { return lower_; }
  const Horizontal& upper() const { return upper_; }

  /// Reads the window of the raster covering the local box [lo, hi] clipped
  /// to the footprint (nothing for a deck profile). Throws InputError naming
  /// the file's parameter for a window that cannot be read or holds NODATA.
  void load(const Horizontal& lo, const Horizontal& hi);

  /// z_b at h (local), h clamped to the footprint. Needs load() of a box holding h.
  double elevation(Horizontal h) const;

 private:
  double profileElevation(double x) const;

  TerrainSettings<Dim> settings_;
  std::string parameter_;  ///< "Nami/Scene/Terrain/File" or ".../Initial Surface File"
  std::optional<RasterFile> file_;
  RasterWindow window_;
  Horizontal lower_{}, upper_{};
};

}  // namespace nami
