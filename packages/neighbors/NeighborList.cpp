#include "neighbors/NeighborList.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>

#include "core/FreedMemory.hpp"

namespace nami {

template <int Dim>
std::size_t NeighborList<Dim>::bytes() const
{
  return (cellOfRow_.capacity() + cellStart_.capacity() + runs_.capacity() + particle_.capacity() +
          indices_.capacity()) *
             sizeof(int) +
         (firstWord_.capacity() + offsets_.capacity()) * sizeof(std::size_t) + mask_.capacity() * sizeof(std::uint64_t);
}

template <int Dim>
void NeighborList<Dim>::release()
{
  const std::size_t pairs = numPairs_;
  *this = NeighborList();
  pairsBeforeRelease_ = pairs;
}

namespace {
// Each global cell is split into refine^Dim sub-cells for the search: the
// (2 refine + 1)^Dim stencil then covers 15.6 R^3 instead of 27 R^3 in 3D.
// The sub-grid is a refinement of the global grid, the same on every rank.
constexpr int reach = 2;  // sub-cells to visit on each side: NeighborList's refine
}  // namespace

namespace {
// Periodic axis `a` of S sub-cells: shifts sub-cell coordinates by S where
// needed so that the particles lie on one stretch of sub-cells, the way the
// open-axis search expects. That is exact when the widest run of empty
// sub-cells around the circle is at least `reach` long: no pair reaches
// across it, so every pair within reach is within reach on the line too.
// Returns false, changing nothing, when there is no such gap (this rank's
// particles go all around the axis; they then get images instead).
template <int Dim>
bool layOutOnLine(std::vector<int>& subCell, int count, int a, int S)
{
  std::vector<char> occupied(S, 0);
  for (int i = 0; i < count; ++i) occupied[subCell[i * Dim + a]] = 1;
  int gapEnd = 0, gapLength = 0, run = 0;
  for (int k = 0; k < 2 * S; ++k) {
    run = occupied[k % S] ? 0 : run + 1;
    if (run > gapLength && run <= S) {
      gapLength = run;
      gapEnd = (k + 1) % S;  // first sub-cell after the gap
    }
  }
  if (gapLength < reach) return false;
  for (int i = 0; i < count; ++i)
    if (subCell[i * Dim + a] < gapEnd) subCell[i * Dim + a] += S;
  return true;
}

// Periodic axis `a` that this rank's particles go all around: each entry
// within `reach` sub-cells of a face gets an image entry one period over, so
// that the stencil of every particle finds its neighbours across the face.
// Images of images (corners) follow from doing the axes one after another.
template <int Dim>
void appendImages(std::vector<int>& subCell, std::vector<int>& particleOf, int a, int S)
{
  const int count = static_cast<int>(particleOf.size());
  for (int e = 0; e < count; ++e) {
    const int s = subCell[e * Dim + a];
    const int shift = s < reach ? S : (s >= S - reach ? -S : 0);
    if (shift == 0) continue;
    particleOf.push_back(particleOf[e]);
    for (int b = 0; b < Dim; ++b) subCell.push_back(subCell[e * Dim + b] + (b == a ? shift : 0));
  }
}

// The local particles sorted into sub-cells, and the stencil as runs of
// 2 reach + 1 sub-cells along axis 0 (offsets of their first sub-cell).
struct SortedCells {
  const int* cellOf;     ///< sub-cell of each local particle
  const int* cellStart;  ///< first sorted entry of each sub-cell
  const int* particle;   ///< the local particle of each sorted entry
  const double* x;       ///< its position, Dim per entry
  const int* runs;
  int numRuns;
};

// The rows as either storage wants them: one bit per candidate, each row
// starting a new word, or the neighbours' local indices.
// The mask words are counted before the scan (a row's candidates are known
// from the sub-cells' starts), so the mask is allocated once at its size.
struct CompactRows {
  std::uint64_t* word;  // the current row's current word, zeroed beforehand
  int c = 0;            // candidate ordinal in the row, modulo 64
  void beginRow(std::size_t) {}
  void candidate(bool neighbour, int)
  {
    *word |= std::uint64_t{neighbour} << c;
    if (++c == 64) {
      ++word;
      c = 0;
    }
  }
  void endRow()
  {
    if (c > 0) ++word;
    c = 0;
  }
};

// Every candidate is written and the count moves on only for a neighbour: no
// branch on a test that goes either way about half the time in 2D. A row
// needs room for all its candidates before its scan, so `indices` is sized
// ahead (its entries from `size` on are scratch) and cut to `size` at the end.
struct IndexRows {
  std::vector<std::size_t>& offsets;
  std::vector<int>& indices;
  std::size_t size = 0;
  int* out = nullptr;  // indices.data() + size
  void beginRow(std::size_t candidates)
  {
    if (size + candidates > indices.size()) indices.resize(std::max(size + candidates, 2 * indices.size()));
    out = indices.data() + size;
  }
  void candidate(bool neighbour, int j)
  {
    *out = j;
    out += neighbour;
  }
  void endRow()
  {
    size = static_cast<std::size_t>(out - indices.data());
    offsets.push_back(size);
  }
};

// The candidate scan of every owned particle, for one kind of displacement
// (plain, or nearest image); returns the number of pairs. A function of its
// own, with its data as arguments, so that the compiler keeps them in
// registers as in a plain loop.
template <int Dim, class Displacement, class Rows>
std::size_t searchRows(int numOwned, ConstFieldView x, const SortedCells& cells, double r2max,
                       Displacement displacement, Rows rows)
{
  constexpr int width = 2 * reach + 1;
  const int* cellStart = cells.cellStart;
  const int* particle = cells.particle;
  const double* sortedX = cells.x;
  std::size_t pairs = 0;
  for (int i = 0; i < numOwned; ++i) {
    double xi[Dim];
    for (int a = 0; a < Dim; ++a) xi[a] = x(i, a);
    const int ci = cells.cellOf[i];
    std::size_t candidates = 0;
    for (int r = 0; r < cells.numRuns; ++r)
      candidates += cellStart[ci + cells.runs[r] + width] - cellStart[ci + cells.runs[r]];
    rows.beginRow(candidates);
    for (int r = 0; r < cells.numRuns; ++r) {
      const int offset = cells.runs[r];
      const int first = cellStart[ci + offset], last = cellStart[ci + offset + width];
      for (int k = first; k < last; ++k) {
        const double* xj = &sortedX[k * Dim];
        double r2 = 0.0;
        for (int a = 0; a < Dim; ++a) {
          const double d = displacement(a, xi[a] - xj[a]);
          r2 += d * d;
        }
        const bool neighbour = (r2 <= r2max) & (particle[k] != i);  // both tested: no branch
        pairs += neighbour;
        rows.candidate(neighbour, particle[k]);
      }
    }
    rows.endRow();
  }
  return pairs;
}
}  // namespace

template <int Dim>
void NeighborList<Dim>::build(const ParticleSet<Dim>& particles, const CellGrid<Dim>& grid, double radius,
                              NeighborStorage storage)
{
  static_assert(reach == refine, "the stencil reaches one cell: refine sub-cells");
  radius_ = radius;
  box_ = grid.periodicBox();
  const int numLocal = particles.numLocal();
  const int numOwned = particles.numOwned();
  const ConstFieldView x = particles.field(fields::position);

  // Sub-cell of every local particle on the global sub-grid.
  std::vector<int> subCell(static_cast<std::size_t>(numLocal) * Dim);
  for (int a = 0; a < Dim; ++a) {
    const double inverseWidth = refine / grid.cellWidth(a);
    const int last = refine * grid.shape()[a] - 1;
    for (int i = 0; i < numLocal; ++i)
      subCell[i * Dim + a] = std::clamp(static_cast<int>((x(i, a) - grid.lower()[a]) * inverseWidth), 0, last);
  }
  // Search entries: every local particle (entry i is particle i), then the
  // images of periodic axes that go all around this rank.
  std::vector<int> particleOf;
  if (box_.any() && numLocal > 0) {
    particleOf.resize(numLocal);
    for (int i = 0; i < numLocal; ++i) particleOf[i] = i;
    // Every axis is laid out before any image is made, so images copy final coordinates.
    std::array<bool, Dim> imaged{};
    for (int a = 0; a < Dim; ++a)
      imaged[a] = box_.periodic(a) && !layOutOnLine<Dim>(subCell, numLocal, a, refine * grid.shape()[a]);
    for (int a = 0; a < Dim; ++a)
      if (imaged[a]) appendImages<Dim>(subCell, particleOf, a, refine * grid.shape()[a]);
  }
  const int numEntries = static_cast<int>(subCell.size() / Dim);

  // The box of sub-cells the entries touch, padded by `reach` empty layers so
  // that stencils need no bounds checks.
  std::array<int, Dim> lo, hi, shape, stride;
  lo.fill(INT_MAX);
  hi.fill(INT_MIN);
  for (int e = 0; e < numEntries; ++e)
    for (int a = 0; a < Dim; ++a) {
      lo[a] = std::min(lo[a], subCell[e * Dim + a]);
      hi[a] = std::max(hi[a], subCell[e * Dim + a]);
    }
  std::size_t numCells = 1;
  for (int a = 0; a < Dim; ++a) {
    if (numEntries == 0) lo[a] = hi[a] = 0;
    lo[a] -= reach;
    shape[a] = hi[a] - lo[a] + 1 + reach;
    stride[a] = static_cast<int>(numCells);
    numCells *= shape[a];
  }

  // Counting sort by sub-cell, then by persistent ID inside each sub-cell.
  std::vector<int> localCell(numEntries);
  cellStart_.assign(numCells + 1, 0);
  for (int e = 0; e < numEntries; ++e) {
    int id = 0;
    for (int a = 0; a < Dim; ++a) id += (subCell[e * Dim + a] - lo[a]) * stride[a];
    localCell[e] = id;
    ++cellStart_[id + 1];
  }
  std::vector<int>().swap(subCell);
  for (std::size_t c = 0; c < numCells; ++c) cellStart_[c + 1] += cellStart_[c];
  particle_.resize(numEntries);  // the particle of each entry, in sub-cell order
  {
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (int e = 0; e < numEntries; ++e) particle_[fill[localCell[e]]++] = particleOf.empty() ? e : particleOf[e];
  }
  const GlobalId* ids = particles.ids();
  for (std::size_t c = 0; c < numCells; ++c)
    if (cellStart_[c + 1] - cellStart_[c] > 1)
      std::sort(particle_.begin() + cellStart_[c], particle_.begin() + cellStart_[c + 1],
                [ids](int p, int q) { return ids[p] < ids[q]; });
  // Entry i is particle i for every local one: the owned rows' sub-cells are the first entries'.
  cellOfRow_.assign(localCell.begin(), localCell.begin() + numOwned);
  std::vector<int>().swap(localCell);

  // Positions copied in sub-cell order, so the candidate scan reads memory
  // sequentially instead of hopping through the particle storage.
  std::vector<double> sortedX(static_cast<std::size_t>(numEntries) * Dim);
  for (int k = 0; k < numEntries; ++k)
    for (int a = 0; a < Dim; ++a) sortedX[k * Dim + a] = x(particle_[k], a);

  // The stencil as runs of 2 reach + 1 sub-cells adjacent along axis 0, which
  // are contiguous in the sorted order, visited in a fixed order.
  runs_.clear();
  for (int k = 0; k < (Dim == 2 ? runWidth : runWidth * runWidth); ++k) {
    int rest = k, offset = -reach;
    for (int a = 1; a < Dim; ++a) {
      offset += (rest % runWidth - reach) * stride[a];
      rest /= runWidth;
    }
    runs_.push_back(offset);
  }

  const SortedCells cells{cellOfRow_.data(), cellStart_.data(), particle_.data(),
                          sortedX.data(),    runs_.data(),      static_cast<int>(runs_.size())};
  numRows_ = numOwned;
  storage_ = storage;
  if (storage == NeighborStorage::Indices) {
    offsets_.assign(1, 0);
    offsets_.reserve(numOwned + 1);
    // After a release the rows start from nothing: sized from the last list
    // (particles move little between rebuilds), not grown by doubling.
    indices_.assign(pairsBeforeRelease_ + pairsBeforeRelease_ / 16, 0);
    withDisplacement(box_, [&](auto displacement) {
      numPairs_ = searchRows<Dim>(numOwned, x, cells, radius * radius, displacement, IndexRows{offsets_, indices_});
    });
    indices_.resize(numPairs_);
    // The sorted cells served the search only.
    for (auto* v : {&cellOfRow_, &cellStart_, &particle_}) std::vector<int>().swap(*v);
  } else {
    firstWord_.resize(numOwned + 1);
    firstWord_[0] = 0;
    for (int i = 0; i < numOwned; ++i) {
      std::size_t candidates = 0;
      for (int offset : runs_)
        candidates += cellStart_[cellOfRow_[i] + offset + runWidth] - cellStart_[cellOfRow_[i] + offset];
      firstWord_[i + 1] = firstWord_[i] + (candidates + 63) / 64;
    }
    // One spare word at the end, which decode() may read past the last row.
    if (mask_.capacity() < firstWord_[numOwned] + 1) {  // after a release: fresh pages, huge where they may be
      mask_ = std::vector<std::uint64_t>();
      mask_.reserve(firstWord_[numOwned] + 1);
      adviseHugePages(mask_.data(), mask_.capacity() * sizeof(std::uint64_t));
    }
    mask_.assign(firstWord_[numOwned] + 1, 0);
    withDisplacement(box_, [&](auto displacement) {
      numPairs_ = searchRows<Dim>(numOwned, x, cells, radius * radius, displacement, CompactRows{mask_.data()});
    });
  }
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(NeighborList)

}  // namespace nami
