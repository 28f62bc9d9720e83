#pragma once
// The particles of a terrain scene on the lattice of spacing dx: lattice
// columns at the horizontal positions lower + (i + 1/2) dx of the footprint,
// nodes at heights z_k = SWL + (k + 1/2) dx, so that the still water surface
// lies half a spacing above the top fluid nodes as in a Tank.
//
// With b the bed elevation at a column (TerrainBed), its nodes with
// z_k >= b are above the bed, and k_b is the lowest of them. A node below the
// bed is solid when some node above the bed, in any column, lies within
// T = Wall Layers dx of it (distance on the lattice, <= T): every lattice node
// within the kernel support (<= T) of a node where fluid can be is then
// solid, on flat beds, steep slopes and vertical faces alike, and the solid
// nodes of a column are the contiguous range [k_low, k_b), with
//   k_low = min over columns c' with r^2 <= L^2 of  k_b(c') - floor(sqrt(L^2 - r^2)),
// r the horizontal offset of c' in spacings and L = Wall Layers. A solid node
// next to a node above the bed (up, or sideways along an axis) is of kind
// Wall, the others Dummy. Fluid fills the nodes of the footprint's columns
// from k_b up to below the surface elevation eta(x): the surface function
// given (the Still Water Level, a wave), or the Initial Surface File.
//
// Buildings (3D, scene/TerrainBuildings.hpp) raise the bed of the columns
// inside their footprints to the roof; the same rule then makes their walls.
//
// Structures (3D, scene/TerrainStructures.hpp) are closed meshes: a node
// above the bed inside one is not open, the other nodes above the bed are.
// The rule above then reads "open" for "above the bed", with o_c, the lowest
// open level of a column, in place of k_b in k_low and in the Wall test (a
// structure standing on the bed turns the bed nodes under it to Dummy or
// leaves them out, as a building's raised bed does). An inside node is solid
// when an open node lies within L of it, Wall when one of its six lattice
// neighbours is open, else Dummy; the others are left out. So a box standing
// on the bed gives the particles a footprint building of its shape gives.
//
// A ring of L columns surrounds the footprint: with Side Walls, its columns'
// "bed" is Wall Top (a vertical wall L dx thick, by the same rule); without,
// the bed of the nearest footprint point continues there (solid only), so
// that fluid at the footprint's edge still sees a full floor.
//
// Columns are numbered in one global order (axis 0 fastest, ring included);
// each rank takes a contiguous range of them and reads only the bed window
// its columns and their neighbours within L need. IDs follow the columns, and
// in a column k upwards (Dummy, Wall, then Fluid and structure nodes), from
// an exclusive scan of the ranks' counts: the same at any rank count.
#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Teuchos_Comm.hpp>

#include "core/ParticleSet.hpp"
#include "scene/TerrainParameters.hpp"

namespace nami {

/// The surface elevation (local z) the fill reaches at a horizontal position.
template <int Dim>
using SurfaceElevation = std::function<double(const Point<Dim - 1>&)>;

template <int Dim>
class TerrainLattice {
 public:
  struct Counts {
    GlobalId fluid = 0, wall = 0, dummy = 0;
    GlobalId total() const { return fluid + wall + dummy; }
  };

  /// Collective. `layers` is L (>= 1). Throws the same InputError on every
  /// rank for an unreadable file or window (naming 'Nami/Scene/Terrain/File'
  /// and the line), NODATA under the footprint, a footprint narrower than one
  /// spacing, and still water below every bed point.
  TerrainLattice(const Teuchos::Comm<int>& comm, const TerrainSettings<Dim>& settings, double dx, int layers,
                 const SurfaceElevation<Dim>& surface);

  /// Over all ranks.
  const Counts& counts() const { return global_; }
  /// This rank's particles: IDs [firstId(), firstId() + localCount()).
  GlobalId firstId() const { return firstId_; }
  GlobalId localCount() const { return local_.total(); }
  /// Lattice columns per horizontal axis, ring included, and this rank's range of them.
  const std::array<long long, Dim - 1>& columns() const { return shape_; }
  long long firstColumn() const { return column0_; }
  long long endColumn() const { return column1_; }
  /// Where the particles lie (half a spacing around every one), over all ranks.
  const Point<Dim>& lower() const { return lower_; }
  const Point<Dim>& upper() const { return upper_; }
  /// The footprint (local coordinates) and the lowest bed on it.
  const Point<Dim - 1>& footprintLower() const { return footLower_; }
  const Point<Dim - 1>& footprintUpper() const { return footUpper_; }
  double spacing() const { return dx_; }

  /// Calls emit(position, kind, building) for this rank's particles in ID
  /// order; building is the index of the building a solid node belongs to
  /// (a node of a building's column at or above the ground, or a node inside
  /// a structure: buildingIndices() counts both), else -1.
  template <class Emit>
  void forEachParticle(Emit&& emit) const
  {
    for (std::size_t c = 0; c < cols_.size(); ++c) {
      const Column& col = cols_[c];
      Point<Dim> x{};
      const Point<Dim - 1> h = centre(column0_ + static_cast<long long>(c));
      for (int a = 0; a + 1 < Dim; ++a) x[a] = h[a];
      for (int k = col.low; k < col.bed; ++k) {
        x[Dim - 1] = level(k);
        emit(x, k < col.wallFrom ? ParticleKind::Dummy : ParticleKind::Wall, k >= col.ground ? col.building : -1);
      }
      std::size_t r = runStart_.empty() ? 0 : runStart_[c], n = runStart_.empty() ? 0 : nodeStart_[c];
      const std::size_t rEnd = runStart_.empty() ? 0 : runStart_[c + 1],
                        nEnd = runStart_.empty() ? 0 : nodeStart_[c + 1];
      const int top = nEnd > n ? std::max(col.surface, structureNodes_[nEnd - 1].level + 1) : col.surface;
      for (int k = col.bed; k < top; ++k) {
        while (r < rEnd && structureRuns_[r].k1 <= k) ++r;
        x[Dim - 1] = level(k);
        if (r < rEnd && structureRuns_[r].k0 <= k) {  // inside a structure
          if (n < nEnd && structureNodes_[n].level == k) {
            emit(x, structureNodes_[n].kind, structureNodes_[n].building);
            ++n;
          }
        } else if (k < col.surface) {
          emit(x, ParticleKind::Fluid, -1);
        }
      }
    }
  }

  /// Buildings over all ranks: the features of the footprint file, and those
  /// standing on the lattice (the others cover no column centre: smaller than
  /// a spacing, or outside the footprint). Zero without buildings.
  long long buildingFeatures() const { return buildingFeatures_; }
  long long buildingsStanding() const { return buildingsStanding_; }
  /// Structures: the Files given, and those with particles on the lattice.
  long long structureFiles() const { return structureFiles_; }
  long long structuresStanding() const { return structuresStanding_; }
  /// Indices a solid node's building may take: the footprint file's
  /// features, then the structures in the order of the Files.
  long long buildingIndices() const { return buildingFeatures_ + structureFiles_; }
  /// Whether some particle belongs to a building or a structure.
  bool hasTaggedSolids() const { return buildingsStanding_ + structuresStanding_ > 0; }
  /// The standing buildings' and structures' indices and ids (a structure's
  /// Name), by index, on every rank.
  const std::vector<std::pair<long long, std::string>>& buildingIds() const { return buildingIds_; }

  /// Horizontal centre of global column `c`, and the height of level k.
  Point<Dim - 1> centre(long long c) const;
  double level(int k) const { return stillWater_ + (k + 0.5) * dx_; }

 private:
  struct Column {
    int low = 0;        ///< first solid level
    int wallFrom = 0;   ///< first Wall level (below: Dummy)
    int bed = 0;        ///< k_b: first level above the bed (from here: Fluid)
    int surface = 0;    ///< first level above the fluid (= bed where none)
    int ground = 0;     ///< first level above the terrain: the bed without a building
    int building = -1;  ///< the building standing on the column, or -1
  };

  double dx_;
  double stillWater_;
  int layers_;
  std::array<long long, Dim - 1> shape_{};
  Point<Dim - 1> footLower_{}, footUpper_{};
  long long column0_ = 0, column1_ = 0;
  std::vector<Column> cols_;
  Counts local_, global_;
  GlobalId firstId_ = 0;
  Point<Dim> lower_{}, upper_{};
  long long buildingFeatures_ = 0, buildingsStanding_ = 0;
  long long structureFiles_ = 0, structuresStanding_ = 0;
  std::vector<std::pair<long long, std::string>> buildingIds_;
  /// With structures: each column's levels inside them and its solid nodes
  /// there, column c's from runStart_[c] and nodeStart_[c] on.
  struct StructureNode {
    int level = 0;
    ParticleKind kind = ParticleKind::Wall;
    int building = -1;
  };
  struct LevelRun {
    int k0 = 0, k1 = 0;
  };
  std::vector<LevelRun> structureRuns_;
  std::vector<StructureNode> structureNodes_;
  std::vector<std::size_t> runStart_, nodeStart_;
};

}  // namespace nami
