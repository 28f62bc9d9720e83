#pragma once
// Neighbour lists of the owned particles: for each, the local indices (owned
// or ghost) of the particles within the search radius, self excluded.
//
// Two storages, the same rows in the same order (NeighborStorage):
// - Compact: at a rebuild the local particles are sorted into sub-cells; the
//   candidates of a row are the particles of the sub-cells of its stencil,
//   taken as runs of adjacent sub-cells in a fixed order, and the row keeps
//   one bit per candidate, set when the candidate lies within the search
//   radius. A row of 141 neighbours in 3D has about 520 candidates, so it
//   costs 66 bytes of bits and an 8-byte offset instead of 564 bytes of
//   indices; the sorted particles (4 bytes per local particle) and the
//   sub-cells' starts are shared by all rows. Visiting a row decodes it.
// - Indices: the rows as compressed-row local indices, 4 bytes a pair:
//   faster to visit (doc/performance.md gives the trade), 8 times larger.
//
// The order inside a row does not depend on the number of ranks: stencil
// runs are visited in a fixed global order and, inside a sub-cell, particles
// by persistent ID. Every rank sees all particles of the cells around its
// own (the ghost plan guarantees it), so a sum over a row adds the same terms
// in the same order at 1, 2 or 3 ranks and gives the same bits.
//
// Across a periodic face the neighbour is the particle itself (not a shifted
// copy: one rank never holds the same ID twice), and the pair's displacement
// is its nearest image, box().nearestImage(), which every operator applies
// through withDisplacement (core/PeriodicBox.hpp).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/CellGrid.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

enum class NeighborStorage { Compact, Indices };

template <int Dim>
class NeighborList {
 public:
  /// Rebuilds from the current positions of owned and ghost particles, which
  /// must lie in the grid's box (on a periodic axis: wrapped into it).
  void build(const ParticleSet<Dim>& particles, const CellGrid<Dim>& grid, double radius,
             NeighborStorage storage = NeighborStorage::Compact);

  int numRows() const { return numRows_; }
  double radius() const { return radius_; }
  /// The periodic axes the list was built with: pair displacements take their nearest image.
  const PeriodicBox<Dim>& box() const { return box_; }
  /// Neighbours over all rows (each pair counted from both sides).
  std::size_t numPairs() const { return numPairs_; }
  /// Bytes held between rebuilds.
  std::size_t bytes() const;
  /// Frees every row (numRows() becomes 0): for a rebuild, whose migration
  /// would otherwise hold the old rows beside the fields it moves.
  void release();

  /// f(j) for each neighbour j of owned particle i, in the row's fixed order.
  template <class F>
  void forEachNeighbor(int i, F&& f) const
  {
    if (storage_ == NeighborStorage::Indices)
      for (std::size_t k = offsets_[i]; k < offsets_[i + 1]; ++k) f(indices_[k]);
    else
      decode(i, f);
  }

 private:
  /// f(j) for each neighbour j of row i, run by run: the run's candidates are
  /// its sorted entries from `first`, their bits a window of the row's mask
  /// from bit c (a window may straddle two words; the mask ends with a spare
  /// word, so the second read stays in it).
  template <class F>
  void decode(int i, F&& f) const
  {
    const std::uint64_t* mask = mask_.data() + firstWord_[i];
    const int* start = cellStart_.data() + cellOfRow_[i];
    const int numRuns = static_cast<int>(runs_.size());
    int c = 0;
    for (int r = 0; r < numRuns; ++r) {
      const int first = start[runs_[r]], n = start[runs_[r] + runWidth] - first;
      for (int done = 0; done < n; done += 64) {
        const int bit = c + done, shift = bit & 63;
        const std::uint64_t* word = mask + (bit >> 6);
        std::uint64_t bits = (word[0] >> shift) | ((word[1] << 1) << (63 - shift));
        if (n - done < 64) bits &= (std::uint64_t{1} << (n - done)) - 1;
        for (; bits != 0; bits &= bits - 1) f(particle_[first + done + __builtin_ctzll(bits)]);
      }
      c += n;
    }
  }

  static constexpr int refine = 2;                 ///< sub-cells per cell and axis
  static constexpr int runWidth = 2 * refine + 1;  ///< sub-cells of a stencil run

  double radius_ = 0.0;
  PeriodicBox<Dim> box_;
  NeighborStorage storage_ = NeighborStorage::Compact;
  int numRows_ = 0;
  std::size_t numPairs_ = 0;
  // Compact:
  std::vector<int> cellOfRow_;             ///< sub-cell of each owned particle
  std::vector<int> cellStart_;             ///< first sorted entry of each sub-cell, and the end
  std::vector<int> runs_;                  ///< the stencil's runs, as offsets of their first sub-cell
  std::vector<int> particle_;              ///< the local particle of each sorted entry
  std::vector<std::size_t> firstWord_{0};  ///< first mask word of each row, and the end
  std::vector<std::uint64_t> mask_;        ///< bit c of a row: its candidate c is a neighbour
  // Indices: the neighbours of row i are indices_[offsets_[i] .. offsets_[i + 1]).
  std::vector<std::size_t> offsets_;
  std::vector<int> indices_;
  std::size_t pairsBeforeRelease_ = 0;  ///< numPairs() when release() was called: the next rows' size
};

}  // namespace nami
