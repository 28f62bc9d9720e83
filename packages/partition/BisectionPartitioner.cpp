// Distributed recursive bisection of the occupied cells.
//
// The ranks are split in two groups, [first, first + n/2) below and the rest
// above, and the cells with them, at the cut that gives the lower group the
// share n/2 of the work; each group is split again until every group is one
// rank. All groups of a level are cut together, from sums over all ranks:
//   1. the bounding box of each group's occupied cells (one MIN all-reduce);
//      its longest side, in length, is the cut's axis;
//   2. the work of each group's cells by slab along that axis (one SUM
//      all-reduce of a histogram as long as the box): the slab where the
//      running sum crosses the target;
//   3. in 2D and 3D the same inside that slab along the next axis (the
//      column), and in 3D inside that column along the last: the cell at
//      which the running sum comes nearest the target is the threshold.
// Nothing is sized by the grid or the particle count: histograms are as long
// as a box side, the tree holds ranks - 1 cuts. Work is counted in integer
// units, so the sums are exact and every rank builds the same tree.
// A group without work is cut across the middle of its box, in proportion to
// its ranks, so that empty space is shared out too.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>

#include <Teuchos_Comm.hpp>

#include "core/RawMpi.hpp"
#include "partition/detail/Backends.hpp"

namespace nami::detail {

namespace {

using Work = long long;              // exact sums in any order
constexpr double workUnit = 1024.0;  // a fluid particle's work is 1

template <int Dim>
struct Group {
  using Index = typename CellGrid<Dim>::Index;
  int firstRank = 0;
  int numRanks = 0;
  Index lo{}, hi{};    ///< the box of cells the group was given, bounds included (may be empty)
  int parent = -1;     ///< the cut whose child this group is
  bool above = false;  ///< which child
};

template <int Dim>
void link(std::vector<typename CellOwnership<Dim>::Cut>& cuts, const Group<Dim>& g, int child)
{
  if (g.parent < 0) return;
  (g.above ? cuts[g.parent].above : cuts[g.parent].below) = child;
}

// Index of the first bin where the running sum passes `target`, and the work before it.
std::pair<int, Work> crossing(const Work* bins, int length, Work target)
{
  Work before = 0;
  for (int b = 0; b < length; ++b) {
    if (before + bins[b] > target) return {b, before};
    before += bins[b];
  }
  return {length - 1, before - bins[length - 1]};
}

// The cut position t in [0, length] whose work before it comes nearest `target` (the first such).
int nearest(const Work* bins, int length, Work target)
{
  Work before = 0, bestGap = target;
  int best = 0;
  for (int t = 1; t <= length; ++t) {
    before += bins[t - 1];
    const Work gap = before > target ? before - target : target - before;
    if (gap < bestGap) {
      bestGap = gap;
      best = t;
    }
  }
  return best;
}

}  // namespace

template <int Dim>
CellOwnership<Dim> bisectCells(const CellGrid<Dim>& grid, const std::vector<CellLoad<Dim>>& loads,
                               const Teuchos::RCP<const Teuchos::Comm<int>>& comm)
{
  using Cut = typename CellOwnership<Dim>::Cut;
  using Index = typename CellGrid<Dim>::Index;
  const MPI_Comm raw = rawMpiComm(*comm);

  // The loads that carry work, in units, and the group each is in (-1: settled).
  std::vector<Index> cells;
  std::vector<Work> units;
  for (const CellLoad<Dim>& load : loads) {
    const Work u = std::llround(load.work * workUnit);
    if (u <= 0) continue;
    cells.push_back(load.cell);
    units.push_back(u);
  }
  std::vector<int> groupOf(cells.size(), 0);

  std::vector<Cut> cuts;
  Group<Dim> root;
  root.numRanks = comm->getSize();
  for (int a = 0; a < Dim; ++a) root.hi[a] = grid.shape()[a] - 1;
  std::vector<Group<Dim>> groups{root};

  while (!groups.empty()) {
    const int numGroups = static_cast<int>(groups.size());

    // 1. Occupied boxes: the minima and the negated maxima in one MIN reduction.
    std::vector<int> bounds(2 * numGroups * Dim, INT_MAX);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const int g = groupOf[i];
      if (g < 0) continue;
      for (int a = 0; a < Dim; ++a) {
        bounds[g * Dim + a] = std::min(bounds[g * Dim + a], cells[i][a]);
        bounds[(numGroups + g) * Dim + a] = std::min(bounds[(numGroups + g) * Dim + a], -cells[i][a]);
      }
    }
    MPI_Allreduce(MPI_IN_PLACE, bounds.data(), static_cast<int>(bounds.size()), MPI_INT, MPI_MIN, raw);
    std::vector<Index> lo(numGroups), hi(numGroups), axes(numGroups), threshold(numGroups);
    std::vector<char> occupied(numGroups);
    for (int g = 0; g < numGroups; ++g) {
      occupied[g] = bounds[g * Dim] != INT_MAX;
      for (int a = 0; a < Dim; ++a) {
        lo[g][a] = occupied[g] ? bounds[g * Dim + a] : groups[g].lo[a];
        hi[g][a] = occupied[g] ? -bounds[(numGroups + g) * Dim + a] : groups[g].hi[a];
      }
      int axis = 0;
      double longest = -1.0;
      for (int a = 0; a < Dim; ++a) {
        const double length = std::max(0, hi[g][a] - lo[g][a] + 1) * grid.cellWidth(a);
        if (length > longest) {
          longest = length;
          axis = a;
        }
      }
      for (int k = 0; k < Dim; ++k) axes[g][k] = (axis + k) % Dim;
      threshold[g].fill(INT_MIN);
    }

    // 2-3. Slab, column, cell: histograms of the occupied groups' work.
    std::vector<Work> target(numGroups, 0);
    for (int k = 0; k < Dim; ++k) {
      std::vector<int> offset(numGroups + 1, 0);
      for (int g = 0; g < numGroups; ++g) {
        const int a = axes[g][k];
        offset[g + 1] = offset[g] + (occupied[g] ? hi[g][a] - lo[g][a] + 1 : 0);
      }
      std::vector<Work> bins(offset[numGroups], 0);
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const int g = groupOf[i];
        if (g < 0) continue;
        bool inside = true;  // in the slab (and column) chosen so far
        for (int j = 0; j < k && inside; ++j) inside = cells[i][axes[g][j]] == threshold[g][axes[g][j]];
        if (inside) bins[offset[g] + cells[i][axes[g][k]] - lo[g][axes[g][k]]] += units[i];
      }
      MPI_Allreduce(MPI_IN_PLACE, bins.data(), static_cast<int>(bins.size()), MPI_LONG_LONG, MPI_SUM, raw);
      for (int g = 0; g < numGroups; ++g) {
        if (!occupied[g]) continue;
        const Work* b = bins.data() + offset[g];
        const int length = offset[g + 1] - offset[g], a = axes[g][k];
        if (k == 0) {
          Work total = 0;
          for (int t = 0; t < length; ++t) total += b[t];
          const int below = groups[g].numRanks / 2;
          target[g] = static_cast<Work>(static_cast<long double>(total) * below / groups[g].numRanks);
        }
        if (k + 1 < Dim) {
          const auto [bin, before] = crossing(b, length, target[g]);
          threshold[g][a] = lo[g][a] + bin;
          target[g] -= before;
        } else {
          threshold[g][a] = lo[g][a] + nearest(b, length, target[g]);
        }
      }
    }

    // The cuts, the next level's groups, and where each load goes.
    std::vector<Group<Dim>> next;
    std::vector<int> cutOf(numGroups), belowOf(numGroups, -1), aboveOf(numGroups, -1);
    for (int g = 0; g < numGroups; ++g) {
      const Group<Dim>& group = groups[g];
      const int a = axes[g][0], below = group.numRanks / 2;
      if (!occupied[g]) {  // across the box, in proportion to the ranks
        const int extent = std::max(0, group.hi[a] - group.lo[a] + 1);
        threshold[g][a] = group.lo[a] + static_cast<int>(static_cast<long long>(extent) * below / group.numRanks);
      }
      const int node = cutOf[g] = static_cast<int>(cuts.size());
      cuts.push_back(Cut{axes[g], threshold[g], -1, -1});
      link(cuts, group, node);

      Group<Dim> lower = group, upper = group;
      lower.numRanks = below;
      upper.firstRank = group.firstRank + below;
      upper.numRanks = group.numRanks - below;
      lower.hi[a] = occupied[g] ? threshold[g][a] : threshold[g][a] - 1;
      upper.lo[a] = threshold[g][a];
      lower.parent = upper.parent = node;
      lower.above = false;
      upper.above = true;
      for (Group<Dim>* child : {&lower, &upper}) {
        int& slot = child == &lower ? belowOf[g] : aboveOf[g];
        if (child->numRanks == 1) {
          link(cuts, *child, -1 - child->firstRank);
        } else {
          slot = static_cast<int>(next.size());
          next.push_back(*child);
        }
      }
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const int g = groupOf[i];
      if (g >= 0) groupOf[i] = CellOwnership<Dim>::before(cells[i], cuts[cutOf[g]]) ? belowOf[g] : aboveOf[g];
    }
    groups = std::move(next);
  }
  return CellOwnership<Dim>::tree(std::move(cuts));
}

template CellOwnership<2> bisectCells<2>(const CellGrid<2>&, const std::vector<CellLoad<2>>&,
                                         const Teuchos::RCP<const Teuchos::Comm<int>>&);
template CellOwnership<3> bisectCells<3>(const CellGrid<3>&, const std::vector<CellLoad<3>>&,
                                         const Teuchos::RCP<const Teuchos::Comm<int>>&);

}  // namespace nami::detail
