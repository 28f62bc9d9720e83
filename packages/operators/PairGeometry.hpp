#pragma once
// The geometry of every pair strictly inside the kernel support, for one set
// of positions: the neighbour j, r_ij = x_i - x_j (its nearest image across a
// periodic face), |r_ij| and F = (dW/dr)/r, row by row in the neighbour
// list's order. A projection step's pair passes (density, viscosity, the
// pressure rows, the pressure gradient, the wall contact) all read the same
// positions; with the geometry stored, a NeighborLoop given it hands each pass
// these values instead of forming them again from the list's candidates, and
// skips the candidates that the search radius's skin holds outside the
// support. The values are those NeighborLoop forms, so every sum is the same
// to the bit. `Neighbors/Pair Geometry` chooses it (Stored in 2D by default:
// about 40 bytes a pair, 1.1 kB a particle at h = 1.5 dx; in 3D 48 bytes a
// pair, more than the whole of a lean run).
//
//   PairGeometry<2> pairs;  pairs.compute(list, x, kernel);   // after the ghosts' positions are current
//   NeighborLoop<2> loop(list, x, kernel, &pairs);             // the passes as before
//   pairs.invalidate();                                        // once positions move: loops recompute
#include <cstddef>
#include <string>
#include <vector>

#include "core/FieldView.hpp"
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

template <int Dim>
class NeighborList;

enum class PairGeometryStorage { Recomputed, Stored };

/// The storage that "Neighbors/Pair Geometry" names in `dim` dimensions (Automatic: Stored in 2D).
inline PairGeometryStorage pairGeometryFromName(const std::string& name, int dim)
{
  return name == "Stored" || (name == "Automatic" && dim == 2) ? PairGeometryStorage::Stored
                                                               : PairGeometryStorage::Recomputed;
}

/// The selection of a pair loop that visits fluid neighbours only: the one
/// a stored geometry's wall and dummy rows can serve (PairGeometry::compute).
struct FluidNeighbours {
  ConstFieldView kind;
  bool operator()(int j) const { return kind(j) == static_cast<double>(ParticleKind::Fluid); }
};

template <int Dim>
class PairGeometry {
 public:
  struct Pair {
    double rij[Dim];
    double r;
    double gradientFactor;  ///< F = (dW/dr)/r
    int j;
  };

  /// Every owned row's pairs inside the support of `kernel`, from the list's
  /// candidates at positions x (owned and ghosts). Given the kind field, a
  /// wall or dummy row keeps its fluid neighbours only: the passes read no
  /// other there (the boundary pressure), and a boundary row's wall and
  /// dummy neighbours are most of its pairs. A loop asked for more of such a
  /// row forms it from the list (holdsEveryNeighbour).
  void compute(const NeighborList<Dim>& list, ConstFieldView x, const Kernel<Dim>& kernel, ConstFieldView kind = {});
  /// The positions have moved: loops given this geometry form their own again until the next compute().
  void invalidate() { current_ = false; }
  /// Frees the storage (for a rebuild's migration); invalidates.
  void release();
  bool current() const { return current_; }
  int numRows() const { return static_cast<int>(offsets_.size()) - 1; }
  std::size_t numPairs() const { return numPairs_; }
  std::size_t bytes() const
  {
    return offsets_.capacity() * sizeof(std::size_t) + pairs_.capacity() * sizeof(Pair) + fluidOnly_.capacity();
  }

  /// False for a row that holds its fluid neighbours only.
  bool holdsEveryNeighbour(int i) const { return fluidOnly_.empty() || !fluidOnly_[i]; }
  /// False when some row holds its fluid neighbours only.
  bool holdsEveryRow() const { return !anyFluidOnly_; }

  /// f(pair) for each stored pair of row i, in the list's order.
  template <class F>
  void forEachPair(int i, F&& f) const
  {
    const Pair* p = pairs_.data();
    for (std::size_t k = offsets_[i], end = offsets_[i + 1]; k < end; ++k) f(p[k]);
  }

 private:
  std::vector<std::size_t> offsets_{0};
  std::vector<Pair> pairs_;      ///< the first numPairs_ hold the pairs; the rest is room for the next step
  std::vector<char> fluidOnly_;  ///< per row, with the kind field: 1 for a wall or dummy row
  bool anyFluidOnly_ = false;
  std::size_t numPairs_ = 0;
  bool current_ = false;
};

}  // namespace nami
