#include "core/CellGrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nami {

template <int Dim>
CellGrid<Dim>::CellGrid(const Point<Dim>& lower, const Point<Dim>& upper, double minCellSize,
                        const std::array<bool, Dim>& periodic)
    : lower_(lower), upper_(upper), numCells_(1), box_(lower, upper, periodic)
{
  if (!(minCellSize > 0.0)) throw std::invalid_argument("cell grid: cell size must be > 0");
  for (int a = 0; a < Dim; ++a) {
    const double length = upper[a] - lower[a];
    if (!(length > 0.0))
      throw std::invalid_argument("cell grid: upper corner must exceed lower corner on axis " + std::to_string(a));
    const double cells = std::max(1.0, std::floor(length / minCellSize));
    if (cells > 2.0e9) throw std::invalid_argument("cell grid: too many cells on axis " + std::to_string(a));
    shape_[a] = static_cast<int>(cells);
    if (periodic[a] && shape_[a] < 3)
      throw std::invalid_argument("cell grid: periodic axis " + std::to_string(a) + " of length " +
                                  std::to_string(length) + " holds fewer than 3 cells of " +
                                  std::to_string(minCellSize));
    width_[a] = length / shape_[a];
    invWidth_[a] = 1.0 / width_[a];
    numCells_ *= shape_[a];
  }
}

template <int Dim>
bool CellGrid<Dim>::contains(const Point<Dim>& x) const
{
  for (int a = 0; a < Dim; ++a)
    if (!(x[a] >= lower_[a] && x[a] <= upper_[a])) return false;
  return true;
}

template <int Dim>
typename CellGrid<Dim>::Index CellGrid<Dim>::cellOf(const Point<Dim>& x) const
{
  Index c;
  for (int a = 0; a < Dim; ++a) {
    const int i = static_cast<int>((x[a] - lower_[a]) * invWidth_[a]);
    c[a] = std::clamp(i, 0, shape_[a] - 1);
  }
  return c;
}

template <int Dim>
CellId CellGrid<Dim>::idOf(const Index& c) const
{
  CellId id = 0;
  for (int a = Dim - 1; a >= 0; --a) id = id * shape_[a] + c[a];
  return id;
}

template <int Dim>
typename CellGrid<Dim>::Index CellGrid<Dim>::indexOf(CellId id) const
{
  Index c;
  for (int a = 0; a < Dim; ++a) {
    c[a] = static_cast<int>(id % shape_[a]);
    id /= shape_[a];
  }
  return c;
}

template <int Dim>
Point<Dim> CellGrid<Dim>::centerOf(const Index& c) const
{
  Point<Dim> x;
  for (int a = 0; a < Dim; ++a) x[a] = lower_[a] + (c[a] + 0.5) * width_[a];
  return x;
}

namespace {
// Bit b of v (b < 32) moved to bit 2 b.
std::uint64_t spreadBy2(std::uint64_t v)
{
  v &= 0xffffffffu;
  v = (v | v << 16) & 0x0000ffff0000ffffu;
  v = (v | v << 8) & 0x00ff00ff00ff00ffu;
  v = (v | v << 4) & 0x0f0f0f0f0f0f0f0fu;
  v = (v | v << 2) & 0x3333333333333333u;
  return (v | v << 1) & 0x5555555555555555u;
}

// Bit b of v (b < 21) moved to bit 3 b.
std::uint64_t spreadBy3(std::uint64_t v)
{
  v &= 0x1fffffu;
  v = (v | v << 32) & 0x001f00000000ffffu;
  v = (v | v << 16) & 0x001f0000ff0000ffu;
  v = (v | v << 8) & 0x100f00f00f00f00fu;
  v = (v | v << 4) & 0x10c30c30c30c30c3u;
  return (v | v << 2) & 0x1249249249249249u;
}
}  // namespace

template <int Dim>
std::uint64_t CellGrid<Dim>::mortonKey(const Index& c) const
{
  // Bit b of c[a] at bit b Dim + a, for the 64 / Dim low bits of each index.
  std::uint64_t key = 0;
  for (int a = 0; a < Dim; ++a) {
    const auto v = static_cast<std::uint64_t>(static_cast<std::uint32_t>(c[a]));
    key |= (Dim == 2 ? spreadBy2(v) : spreadBy3(v)) << a;
  }
  return key;
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(CellGrid)

}  // namespace nami
