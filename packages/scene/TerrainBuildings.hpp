#pragma once
// The buildings of a 3D terrain scene on the lattice columns of a
// TerrainLattice. A column whose centre lies inside a footprint carries the
// building: its bed is raised to the roof, so that the lattice's rule for
// solid nodes (every node below the bed within the wall thickness of a node
// above it) puts walls on the building's faces and roof, dummy layers inside
// them and nothing deeper, on a base that follows the terrain.
//
// A building's base is the lowest bed elevation at its columns, so that its
// flat roof lies at base + height (or at the roof elevation given) and no
// column of it stands below the ground. A rank reads the footprint file
// feature by feature and keeps the buildings that reach its columns, with
// all their columns: every rank that sees a building finds the same base.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "scene/TerrainParameters.hpp"

namespace nami {

/// The horizontal lattice of a 3D terrain scene: column (i, j) has its
/// centre at first + (i, j) dx and the global number j nx + i; the footprint
/// holds the columns i in [i0, i1), j in [j0, j1).
struct LatticeColumns {
  PlanePoint first{};
  double dx = 0.0;
  long long nx = 0, ny = 0;
  long long i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  PlanePoint centre(long long i, long long j) const
  {
    return {first[0] + static_cast<double>(i) * dx, first[1] + static_cast<double>(j) * dx};
  }
};

class TerrainBuildings {
 public:
  /// Reads settings.buildingsFile (local coordinates: minus Offset) and keeps
  /// the buildings with a footprint column among the global columns
  /// [first, end). Throws InputError naming 'Nami/Scene/Terrain/Buildings/File'
  /// for a file readFootprints refuses.
  TerrainBuildings(const TerrainSettings<3>& settings, const LatticeColumns& grid, long long first, long long end);

  /// The horizontal box (local) the kept buildings' columns cover; false when none is kept.
  bool bounds(PlanePoint& lower, PlanePoint& upper) const;

  /// Fixes the roofs from the bed (loaded over bounds()). Throws InputError
  /// naming the file and the building for a roof not above its base.
  void standOn(const std::function<double(const PlanePoint&)>& bed);

  /// The building standing on global column c in [first, end) (its index
  /// among the file's features), or -1; and its roof elevation there.
  long long buildingAt(long long c) const;
  double roofAt(long long c) const;

  /// Features in the file, and the buildings whose first column (in global
  /// order) lies in [owned0, owned1): summed over ranks that own disjoint
  /// ranges, the buildings standing on the lattice.
  std::size_t features() const { return features_; }
  long long firstColumnsIn(long long owned0, long long owned1) const;
  /// Index and id of those buildings.
  std::vector<std::pair<long long, std::string>> idsOfFirstColumnsIn(long long owned0, long long owned1) const;

 private:
  struct Placed {
    Footprint footprint;
    std::vector<long long> columns;  ///< global numbers, increasing
    double roof = 0.0;
  };

  std::string file_;
  double verticalFactor_ = 1.0;
  double offsetUp_ = 0.0;
  LatticeColumns grid_;
  long long first_ = 0;
  std::size_t features_ = 0;
  std::vector<Placed> placed_;
  std::vector<int> at_;  ///< per column of [first, end): index into placed_, or -1
};

}  // namespace nami
