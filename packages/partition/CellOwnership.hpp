#pragma once
// Which rank owns each cell of the background grid, the same answer on every
// rank. A particle belongs to the owner of its cell.
//
// Two forms:
//   - a bisection tree (the default partition): one cut per pair of children,
//     so it holds 2 (ranks - 1) cuts whatever the size of the grid, and a
//     lookup descends log2(ranks) levels;
//   - a table with one owner per cell of the grid (METIS and Zoltan2's RCB):
//     4 bytes a cell on every rank, for runs whose grid fits one node.
//
// A cut orders cells lexicographically along a permutation of the axes
// (its own axis first) and sends the cells before its threshold cell below.
// Cutting inside a slab and a column this way balances to one cell's work,
// where a plane between slabs could only balance to a slab's.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/CellGrid.hpp"

namespace nami {

template <int Dim>
class CellOwnership {
 public:
  using Index = typename CellGrid<Dim>::Index;

  /// A node of the bisection tree. A child >= 0 is another node; a child < 0
  /// is the leaf rank -1 - child.
  struct Cut {
    Index axes{};       ///< axes in the order the cells are compared, the cut's axis first
    Index threshold{};  ///< the first cell, in that order, that goes above
    int below = -1;
    int above = -1;
  };

  /// No partition yet: empty() is true.
  CellOwnership() = default;

  /// Every cell owned by `rank` (a one-rank run).
  static CellOwnership single(int rank)
  {
    CellOwnership o;
    o.singleRank_ = rank;
    return o;
  }
  /// The tree whose root is cuts[0].
  static CellOwnership tree(std::vector<Cut> cuts)
  {
    CellOwnership o;
    o.cuts_ = std::move(cuts);
    return o;
  }
  /// One owner per cell, indexed by grid.idOf.
  static CellOwnership table(const CellGrid<Dim>& grid, std::vector<int> owner)
  {
    CellOwnership o;
    o.grid_ = grid;
    o.table_ = std::move(owner);
    return o;
  }

  bool empty() const { return singleRank_ < 0 && cuts_.empty() && table_.empty(); }
  bool isTree() const { return !cuts_.empty(); }
  const std::vector<Cut>& cuts() const { return cuts_; }

  int ownerOf(const Index& c) const
  {
    if (!table_.empty()) return table_[grid_->idOf(c)];
    if (cuts_.empty()) return singleRank_;
    int node = 0;
    for (;;) {
      const Cut& cut = cuts_[node];
      const int next = before(c, cut) ? cut.below : cut.above;
      if (next < 0) return -1 - next;
      node = next;
    }
  }

  /// Bytes this object holds on each rank.
  std::size_t bytes() const { return cuts_.capacity() * sizeof(Cut) + table_.capacity() * sizeof(int); }

  /// True when cell c comes before the cut's threshold in the cut's axis order.
  static bool before(const Index& c, const Cut& cut)
  {
    for (int k = 0; k < Dim; ++k) {
      const int a = cut.axes[k];
      if (c[a] != cut.threshold[a]) return c[a] < cut.threshold[a];
    }
    return false;
  }

 private:
  int singleRank_ = -1;
  std::vector<Cut> cuts_;
  std::optional<CellGrid<Dim>> grid_;  ///< the table's grid
  std::vector<int> table_;
};

}  // namespace nami
