// The cell grid's Z-order key against its definition: bit b of index a of a
// cell is bit b Dim + a of its key (for the 64 / Dim low bits of each index),
// and no other bit is set; checked bit by bit on the grid's corners and on
// pseudo-random cells of a grid as large as the key allows.
#include <cstdint>
#include <random>

#include <Teuchos_UnitTestHarness.hpp>

#include "core/CellGrid.hpp"

namespace {
using namespace nami;

template <int Dim>
std::uint64_t keyByDefinition(const typename CellGrid<Dim>::Index& c)
{
  std::uint64_t key = 0;
  for (int b = 0; b < 64 / Dim; ++b)
    for (int a = 0; a < Dim; ++a)
      if ((static_cast<std::uint64_t>(c[a]) >> b) & 1u) key |= std::uint64_t{1} << (b * Dim + a);
  return key;
}

template <int Dim>
void checkMortonKey(Teuchos::FancyOStream& out, bool& success)
{
  // 2^20 cells an axis: the key's 21 (3D) or 32 (2D) bits an index are all reached below.
  const int cells = 1 << 20;
  Point<Dim> lo, hi;
  lo.fill(0.0);
  hi.fill(static_cast<double>(cells));
  const CellGrid<Dim> grid(lo, hi, 1.0);
  std::mt19937 random(12345);
  std::uniform_int_distribution<int> index(0, cells - 1);
  int wrong = 0, checked = 0;
  typename CellGrid<Dim>::Index c{};
  for (int corner = 0; corner < (1 << Dim); ++corner) {
    for (int a = 0; a < Dim; ++a) c[a] = (corner >> a) & 1 ? cells - 1 : 0;
    wrong += grid.mortonKey(c) != keyByDefinition<Dim>(c);
    ++checked;
  }
  for (int n = 0; n < 100000; ++n) {
    for (int a = 0; a < Dim; ++a) c[a] = index(random);
    wrong += grid.mortonKey(c) != keyByDefinition<Dim>(c);
    ++checked;
  }
  // The first cells in Z order: (0,0), (1,0), (0,1), (1,1), ...
  for (int k = 0; k < (1 << Dim); ++k) {
    for (int a = 0; a < Dim; ++a) c[a] = (k >> a) & 1;
    wrong += grid.mortonKey(c) != static_cast<std::uint64_t>(k);
    ++checked;
  }
  out << "cells checked " << checked << ", wrong keys " << wrong << "\n";
  TEST_EQUALITY_CONST(wrong, 0);
}

TEUCHOS_UNIT_TEST(CellGrid, MortonKeyInterleavesTheIndexBits2D)
{
  checkMortonKey<2>(out, success);
}
TEUCHOS_UNIT_TEST(CellGrid, MortonKeyInterleavesTheIndexBits3D)
{
  checkMortonKey<3>(out, success);
}

}  // namespace
