#pragma once
// The "Terrain" sublist of the Scene (Type = Terrain): a bed from an
// elevation raster (3D, or one raster row or column in 2D) or from a
// piecewise-linear profile in the deck (2D), still water above it, and
// optional vertical walls closing the footprint. The last axis is up.
//
// Coordinates: the deck's Crop, Profile and raster values are in the
// raster's own coordinates; the scene's are local ones,
//   horizontal  x_local = x_raster - Offset                (in double)
//   vertical    z_local = s Vertical Scale z_raster - Offset_z,
// s = -1 with Depth Positive Down, else +1. Still Water Level and Wall Top
// are local.
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "core/Dimension.hpp"
#include "structures/BuildingFootprints.hpp"

namespace nami {

enum class ProfileSource { Deck, RasterRow, RasterColumn };

template <int Dim>
struct TerrainSettings {
  std::string file;             ///< empty for a deck profile
  std::string surfaceFile;      ///< Initial Surface File: empty = the still water level everywhere
  std::string format;           ///< "Auto", "ESRI ASCII", "XYZ" or "GDAL"
  double verticalFactor = 1.0;  ///< s Vertical Scale
  Point<Dim> offset{};
  bool hasCrop = false;
  Point<Dim - 1> cropLower{};  ///< raster coordinates
  Point<Dim - 1> cropUpper{};
  double stillWaterLevel = 0.0;
  ProfileSource profile = ProfileSource::Deck;  ///< 2D only
  double profilePosition = 0.0;                 ///< raster y of the row, or x of the column
  std::vector<double> profileX, profileZ;       ///< raster coordinates (Deck)
  int wallLayers = 0;                           ///< 0: as many as fill the kernel support
  bool sideWalls = false;
  double wallTop = 0.0;
  /// Buildings sublist (3D only): the footprint file (empty: none) and how
  /// to read it; heights scaled by |Vertical Scale|, roofs as elevations.
  std::string buildingsFile;
  FootprintOptions buildings;
  /// Structures sublist (3D only): closed triangle meshes, their names (one
  /// each, defaults filled in) and their Format.
  std::vector<std::string> structureFiles;
  std::vector<std::string> structureNames;
  std::string structureFormat = "Auto";
};

/// Declares the "Terrain" sublist of the Scene.
void declareTerrainParameters(Teuchos::ParameterList& scene, int dim);

/// The settings of a validated "Terrain" sublist; throws InputError (naming
/// the parameter) for a missing File, Crop or Offset of the wrong length, a
/// crop with its upper corner not above its lower one, a profile whose X do
/// not increase or whose Z are not as many, a Wall Top not above the Still
/// Water Level, an Initial Surface File with a deck profile, a Buildings
/// File or Structures Files in 2D, and Structures Names not one per file.
template <int Dim>
TerrainSettings<Dim> terrainFromParameters(const Teuchos::ParameterList& terrainList);

}  // namespace nami
