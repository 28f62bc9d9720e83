#include "neighbors/NeighborList.hpp"

#include <algorithm>
#include <array>
#include <climits>

namespace nami {

template <int Dim>
std::size_t NeighborList<Dim>::bytes() const
{
  return (offsets_.capacity() + indices_.capacity()) * sizeof(int);
}

namespace {
// Each global cell is split into refine^Dim sub-cells for the search: the
// (2 refine + 1)^Dim stencil then covers 15.6 R^3 instead of 27 R^3 in 3D.
// The sub-grid is a refinement of the global grid, the same on every rank.
constexpr int refine = 2;
constexpr int reach = refine;  // sub-cells to visit on each side
}  // namespace

template <int Dim>
void NeighborList<Dim>::build(const ParticleSet<Dim>& particles, const CellGrid<Dim>& grid, double radius)
{
  radius_ = radius;
  const int numLocal = particles.numLocal();
  const int numOwned = particles.numOwned();
  const ConstFieldView x = particles.field(fields::position);

  // Sub-cell of every local particle, and the box of sub-cells they touch,
  // padded by `reach` empty layers so that stencils need no bounds checks.
  std::array<int, Dim> lo, hi, shape, stride;
  lo.fill(INT_MAX);
  hi.fill(INT_MIN);
  std::vector<int> subCell(static_cast<std::size_t>(numLocal) * Dim);
  for (int a = 0; a < Dim; ++a) {
    const double inverseWidth = refine / grid.cellWidth(a);
    const int last = refine * grid.shape()[a] - 1;
    for (int i = 0; i < numLocal; ++i) {
      const int c = std::clamp(static_cast<int>((x(i, a) - grid.lower()[a]) * inverseWidth), 0, last);
      subCell[i * Dim + a] = c;
      lo[a] = std::min(lo[a], c);
      hi[a] = std::max(hi[a], c);
    }
  }
  std::size_t numCells = 1;
  for (int a = 0; a < Dim; ++a) {
    if (numLocal == 0) lo[a] = hi[a] = 0;
    lo[a] -= reach;
    shape[a] = hi[a] - lo[a] + 1 + reach;
    stride[a] = static_cast<int>(numCells);
    numCells *= shape[a];
  }

  // Counting sort by sub-cell, then by persistent ID inside each sub-cell.
  std::vector<int> localCell(numLocal), cellStart(numCells + 1, 0);
  for (int i = 0; i < numLocal; ++i) {
    int id = 0;
    for (int a = 0; a < Dim; ++a) id += (subCell[i * Dim + a] - lo[a]) * stride[a];
    localCell[i] = id;
    ++cellStart[id + 1];
  }
  for (std::size_t c = 0; c < numCells; ++c) cellStart[c + 1] += cellStart[c];
  std::vector<int> sorted(numLocal);
  {
    std::vector<int> fill(cellStart.begin(), cellStart.end() - 1);
    for (int i = 0; i < numLocal; ++i) sorted[fill[localCell[i]]++] = i;
  }
  const GlobalId* ids = particles.ids();
  for (std::size_t c = 0; c < numCells; ++c)
    if (cellStart[c + 1] - cellStart[c] > 1)
      std::sort(sorted.begin() + cellStart[c], sorted.begin() + cellStart[c + 1],
                [ids](int p, int q) { return ids[p] < ids[q]; });

  // Positions copied in sub-cell order, so the candidate scan reads memory
  // sequentially instead of hopping through the particle storage.
  std::vector<double> sortedX(static_cast<std::size_t>(numLocal) * Dim);
  for (int k = 0; k < numLocal; ++k)
    for (int a = 0; a < Dim; ++a) sortedX[k * Dim + a] = x(sorted[k], a);

  // The stencil as runs of 2 reach + 1 sub-cells adjacent along axis 0, which
  // are contiguous in the sorted order, visited in a fixed order.
  constexpr int width = 2 * reach + 1;
  std::vector<int> runs;
  for (int k = 0; k < (Dim == 2 ? width : width * width); ++k) {
    int rest = k, offset = -reach;
    for (int a = 1; a < Dim; ++a) {
      offset += (rest % width - reach) * stride[a];
      rest /= width;
    }
    runs.push_back(offset);
  }

  const double r2max = radius * radius;
  offsets_.assign(1, 0);
  offsets_.reserve(numOwned + 1);
  indices_.clear();
  for (int i = 0; i < numOwned; ++i) {
    double xi[Dim];
    for (int a = 0; a < Dim; ++a) xi[a] = x(i, a);
    const int ci = localCell[i];
    for (int offset : runs) {
      const int first = cellStart[ci + offset], last = cellStart[ci + offset + width];
      for (int k = first; k < last; ++k) {
        const double* xj = &sortedX[k * Dim];
        double r2 = 0.0;
        for (int a = 0; a < Dim; ++a) {
          const double d = xi[a] - xj[a];
          r2 += d * d;
        }
        if (r2 <= r2max && sorted[k] != i) indices_.push_back(sorted[k]);
      }
    }
    offsets_.push_back(static_cast<int>(indices_.size()));
  }
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(NeighborList)

}  // namespace nami
