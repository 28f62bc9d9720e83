#pragma once
// The structures of a 3D terrain scene: closed triangle meshes
// (structures/TriangleMesh.hpp) in local coordinates, cut by the lattice's
// vertical lines. A node of a column at level z lies inside a structure
// when enter <= z < leave for a section of the column's line through it;
// where structures overlap, the one listed first owns the node. Which of
// the inside nodes become walls, which dummies and which are left out is
// the lattice's rule (scene/TerrainLattice.hpp).
#include <functional>
#include <string>
#include <vector>

#include "scene/TerrainParameters.hpp"
#include "structures/TriangleMesh.hpp"

namespace nami {

/// The levels [k0, k1) of a column inside structure `structure` (its place in the Files).
struct StructureRun {
  int k0 = 0, k1 = 0;
  int structure = -1;
};

class TerrainStructures {
 public:
  /// Reads every file of settings.structureFiles whole (a structure's mesh is
  /// input, not sized by the particles) into local coordinates, keeping the
  /// triangles over the horizontal window [lower, upper]. `levelAbove(z)` is
  /// the lattice's first level at or above z. Throws InputError naming
  /// 'Nami/Scene/Terrain/Structures/Files', the file and the reason for a
  /// mesh that cannot be read or is not closed.
  TerrainStructures(const TerrainSettings<3>& settings, const PlanePoint& lower, const PlanePoint& upper, double dx,
                    std::function<int(double)> levelAbove);

  std::size_t count() const { return sections_.size(); }

  /// The runs of levels inside structures on the vertical line through h
  /// (local), increasing and disjoint; empty runs are left out.
  std::vector<StructureRun> runs(const PlanePoint& h) const;

 private:
  std::vector<VerticalSections> sections_;
  std::function<int(double)> levelAbove_;
};

}  // namespace nami
