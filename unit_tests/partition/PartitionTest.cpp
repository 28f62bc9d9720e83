// Partitions of three work fields (uniform, a dense off-centre block in an
// empty domain, no work at all) on 2D and 3D grids, at the rank count the
// test runs with, the work handed in the way ranks hold it (cells split
// between ranks and repeated on a rank): valid owners, the same on every
// rank, balanced, every rank with work, and compact parts (few cut neighbour
// pairs). The bisection also on a grid of 1e15 cells, which no table could
// hold, and its tree on a hand-made case.
#include <algorithm>
#include <climits>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "partition/CellPartitioner.hpp"

namespace {
using nami::CellGrid;
using nami::CellLoad;
using nami::CellOwnership;
using nami::PartitionMethod;

enum class Field { Uniform, Block, Empty };
const Field allFields[] = {Field::Uniform, Field::Block, Field::Empty};
const char* fieldName(Field f)
{
  return f == Field::Uniform ? "uniform" : f == Field::Block ? "block" : "empty";
}

// 120 x 90 and 40 x 30 x 24 unit cells.
template <int Dim>
CellGrid<Dim> makeGrid()
{
  if constexpr (Dim == 2)
    return CellGrid<2>({0.0, 0.0}, {120.0, 90.0}, 1.0);
  else
    return CellGrid<3>({0.0, 0.0, 0.0}, {40.0, 30.0, 24.0}, 1.0);
}

template <int Dim>
std::vector<double> weightsOf(const CellGrid<Dim>& grid, Field field)
{
  std::vector<double> w(grid.numCells(), field == Field::Uniform ? 3.0 : 0.0);
  if (field != Field::Block) return w;
  for (nami::CellId id = 0; id < grid.numCells(); ++id) {  // the block [shape/5, shape/5 + shape/2) per axis
    const auto c = grid.indexOf(id);
    bool inside = true;
    for (int a = 0; a < Dim; ++a) {
      const int lo = grid.shape()[a] / 5;
      inside = inside && c[a] >= lo && c[a] < lo + grid.shape()[a] / 2;
    }
    if (inside) w[id] = 10.0;
  }
  return w;
}

// This rank's share of the weights: every third cell split over all ranks,
// the others whole on one rank, every fifth of those in two halves.
template <int Dim>
std::vector<CellLoad<Dim>> loadsOf(const CellGrid<Dim>& grid, const std::vector<double>& w, int rank, int size)
{
  std::vector<CellLoad<Dim>> loads;
  for (nami::CellId id = 0; id < grid.numCells(); ++id) {
    if (w[id] == 0.0) continue;
    const auto cell = grid.indexOf(id);
    if (id % 3 == 0) {
      loads.push_back({cell, w[id] / size});
    } else if (id % size == rank) {
      if (id % 5 == 1) {
        loads.push_back({cell, 0.5 * w[id]});
        loads.push_back({cell, 0.5 * w[id]});
      } else {
        loads.push_back({cell, w[id]});
      }
    }
  }
  return loads;
}

long long checksum(const std::vector<int>& owner)  // FNV-1a
{
  std::uint64_t h = 14695981039346656037ull;
  for (int o : owner) h = (h ^ static_cast<std::uint64_t>(o)) * 1099511628211ull;
  return static_cast<long long>(h);
}

// Neighbour pairs (the 3^Dim block, each pair once): all of them, and those split between ranks.
template <int Dim>
void countEdges(const CellGrid<Dim>& grid, const std::vector<int>& owner, long& edges, long& cut)
{
  edges = cut = 0;
  for (nami::CellId id = 0; id < grid.numCells(); ++id)
    grid.forEachNeighborCell(grid.indexOf(id), [&](const typename CellGrid<Dim>::Index& n) {
      const nami::CellId other = grid.idOf(n);
      if (other <= id) return;
      ++edges;
      if (owner[other] != owner[id]) ++cut;
    });
}

template <int Dim>
void checkMethod(PartitionMethod method, Teuchos::FancyOStream& out, bool& success)
{
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const int size = comm->getSize();
  const CellGrid<Dim> grid = makeGrid<Dim>();
  for (Field field : allFields) {
    const std::vector<double> w = weightsOf(grid, field);
    const CellOwnership<Dim> ownership =
        nami::partitionCells(method, grid, loadsOf(grid, w, comm->getRank(), size), comm);
    std::vector<int> owner(grid.numCells());
    int outOfRange = 0;
    for (nami::CellId id = 0; id < grid.numCells(); ++id) {
      owner[id] = ownership.ownerOf(grid.indexOf(id));
      outOfRange += owner[id] < 0 || owner[id] >= size;
    }
    TEST_EQUALITY_CONST(outOfRange, 0);
    if (outOfRange) return;
    if (method == PartitionMethod::Bisection && size > 1) {  // a tree, whatever the grid
      TEST_ASSERT(ownership.isTree());
      TEST_EQUALITY(static_cast<int>(ownership.cuts().size()), size - 1);
    }

    const long long hash = checksum(owner);
    long long minHash = 0, maxHash = 0;
    Teuchos::reduceAll<int, long long>(*comm, Teuchos::REDUCE_MIN, hash, Teuchos::outArg(minHash));
    Teuchos::reduceAll<int, long long>(*comm, Teuchos::REDUCE_MAX, hash, Teuchos::outArg(maxHash));
    TEST_EQUALITY(minHash, maxHash);

    // Without work the partitioner splits the cells evenly: measure that.
    const std::vector<double> balanced = field == Field::Empty ? std::vector<double>(w.size(), 1.0) : w;
    std::vector<double> load(size, 0.0);
    std::vector<int> weightedCells(size, 0);
    double total = 0.0;
    for (std::size_t c = 0; c < owner.size(); ++c) {
      load[owner[c]] += balanced[c];
      total += balanced[c];
      if (balanced[c] > 0.0) ++weightedCells[owner[c]];
    }
    const double imbalance = *std::max_element(load.begin(), load.end()) / (total / size);
    long edges = 0, cut = 0;
    countEdges(grid, owner, edges, cut);
    out << nami::partitionMethodName(method) << " " << Dim << "D " << fieldName(field) << " on " << size
        << " ranks: imbalance " << std::to_string(imbalance) << ", cut " << cut << " of " << edges
        << " neighbour pairs\n";
    TEST_COMPARE(imbalance, <=, 1.05);
    for (int r = 0; r < size; ++r) TEST_COMPARE(weightedCells[r], >=, 1);

    // A random assignment cuts a fraction 1 - 1/size of the pairs; compact parts far fewer.
    if (size > 1) TEST_COMPARE(cut, <, 0.25 * edges * (1.0 - 1.0 / size));
  }
}
}  // namespace

TEUCHOS_UNIT_TEST(CellPartitioner, Bisection2D)
{
  checkMethod<2>(PartitionMethod::Bisection, out, success);
}
TEUCHOS_UNIT_TEST(CellPartitioner, Bisection3D)
{
  checkMethod<3>(PartitionMethod::Bisection, out, success);
}
TEUCHOS_UNIT_TEST(CellPartitioner, Metis2D)
{
  checkMethod<2>(PartitionMethod::Metis, out, success);
}
TEUCHOS_UNIT_TEST(CellPartitioner, Metis3D)
{
  checkMethod<3>(PartitionMethod::Metis, out, success);
}
TEUCHOS_UNIT_TEST(CellPartitioner, Rcb2D)
{
  checkMethod<2>(PartitionMethod::Rcb, out, success);
}
TEUCHOS_UNIT_TEST(CellPartitioner, Rcb3D)
{
  checkMethod<3>(PartitionMethod::Rcb, out, success);
}

// 1e5 cells a side, 1e15 in all: the bisection balances a few thousand loaded
// cells scattered over it; a table over the grid is refused.
TEUCHOS_UNIT_TEST(CellPartitioner, BisectionOfAGridNoTableHolds)
{
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const int rank = comm->getRank(), size = comm->getSize();
  const CellGrid<3> grid({0.0, 0.0, 0.0}, {1.0e5, 1.0e5, 1.0e5}, 1.0);
  TEST_EQUALITY_CONST(grid.numCells(), 1000000000000000LL);
  std::vector<CellLoad<3>> mine;  // a 40^3 block near one corner and a 20^3 block near the other, by rank
  std::vector<CellGrid<3>::Index> all;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      for (int k = 0; k < 40; ++k) all.push_back({100 + i, 2000 + j, 300 + k});
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) all.push_back({99000 + i, 90000 + j, 70000 + k});
  for (std::size_t n = 0; n < all.size(); ++n)
    if (static_cast<int>(n % size) == rank) mine.push_back({all[n], 1.0});
  const auto ownership = nami::partitionCells(PartitionMethod::Bisection, grid, mine, comm);
  std::vector<double> load(size, 0.0);
  for (const auto& c : all) load[ownership.ownerOf(c)] += 1.0;
  const double largest = *std::max_element(load.begin(), load.end());
  out << size << " ranks: largest share " << largest << " of " << all.size() << ", tree bytes " << ownership.bytes()
      << "\n";
  TEST_COMPARE(largest, <=, 1.01 * static_cast<double>(all.size()) / size + 1.0);
  TEST_COMPARE(ownership.bytes(), <=, static_cast<std::size_t>(size) * sizeof(CellOwnership<3>::Cut));
  if (size > 1) {
    TEST_THROW(nami::partitionCells(PartitionMethod::Metis, grid, mine, comm), std::invalid_argument);
  }
}

TEUCHOS_UNIT_TEST(CellPartitioner, TreeLookupOfHandMadeCase)
{
  // Root: cells before (2, 1) in x-then-y order go below, to rank 0; above,
  // cells before y = 3 (then x = INT_MIN: whole rows) go to rank 1, the rest to 2.
  using Cut = CellOwnership<2>::Cut;
  const auto ownership = CellOwnership<2>::tree({Cut{{0, 1}, {2, 1}, -1, 1}, Cut{{1, 0}, {INT_MIN, 3}, -2, -3}});
  TEST_EQUALITY_CONST(ownership.ownerOf({1, 7}), 0);
  TEST_EQUALITY_CONST(ownership.ownerOf({2, 0}), 0);
  TEST_EQUALITY_CONST(ownership.ownerOf({2, 1}), 1);
  TEST_EQUALITY_CONST(ownership.ownerOf({5, 2}), 1);
  TEST_EQUALITY_CONST(ownership.ownerOf({2, 3}), 2);
  TEST_EQUALITY_CONST(ownership.ownerOf({9, 9}), 2);
  TEST_EQUALITY_CONST(CellOwnership<2>::single(0).ownerOf({4, 4}), 0);
  TEST_ASSERT(CellOwnership<2>().empty());
}

TEUCHOS_UNIT_TEST(CellPartitioner, RejectsBadLoadsOnEveryRank)
{
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const CellGrid<2> grid = makeGrid<2>();
  for (PartitionMethod m : {PartitionMethod::Bisection, PartitionMethod::Metis, PartitionMethod::Rcb}) {
    std::vector<CellLoad<2>> outside, negative;
    if (comm->getRank() == 0) {  // only one rank holds the bad load; all must throw
      outside.push_back({{120, 3}, 1.0});
      negative.push_back({{4, 3}, -1.0});
    }
    TEST_THROW(nami::partitionCells(m, grid, outside, comm), std::invalid_argument);
    TEST_THROW(nami::partitionCells(m, grid, negative, comm), std::invalid_argument);
  }
}

TEUCHOS_UNIT_TEST(CellPartitioner, NamesRoundTripAndRejectUnknown)
{
  for (PartitionMethod m : {PartitionMethod::Bisection, PartitionMethod::Metis, PartitionMethod::Rcb})
    TEST_ASSERT(nami::partitionMethodFromName(nami::partitionMethodName(m)) == m);
  TEST_ASSERT(nami::partitionMethodNames() == std::vector<std::string>({"Bisection", "METIS", "RCB"}));
  std::string message;
  try {
    nami::partitionMethodFromName("ParMETIS");
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  TEST_ASSERT(message.find("\"Bisection\"") != std::string::npos && message.find("\"METIS\"") != std::string::npos &&
              message.find("\"RCB\"") != std::string::npos);
}
