// Partitions of three weight fields (uniform, a dense off-centre block in an
// empty domain, no particles at all) on 2D and 3D grids, at the rank count
// the test runs with: valid owners, the same vector on every rank, balanced,
// every rank with work, and compact parts (few cut neighbour pairs).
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
using nami::PartitionMethod;

enum class Field { Uniform, Block, Empty };
const Field allFields[] = {Field::Uniform, Field::Block, Field::Empty};
const char* fieldName(Field f)
{
  return f == Field::Uniform ? "uniform" : f == Field::Block ? "block" : "empty";
}

// 40 x 30 and 16 x 12 x 10 unit cells.
template <int Dim>
CellGrid<Dim> makeGrid()
{
  if constexpr (Dim == 2)
    return CellGrid<2>({0.0, 0.0}, {40.0, 30.0}, 1.0);
  else
    return CellGrid<3>({0.0, 0.0, 0.0}, {16.0, 12.0, 10.0}, 1.0);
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
    const std::vector<int> owner = nami::partitionCells(method, grid, w, comm);
    TEST_EQUALITY(static_cast<nami::CellId>(owner.size()), grid.numCells());
    if (static_cast<nami::CellId>(owner.size()) != grid.numCells()) return;

    int outOfRange = 0;
    for (int o : owner) outOfRange += (o < 0 || o >= size);
    TEST_EQUALITY_CONST(outOfRange, 0);
    if (outOfRange) return;

    const long long hash = checksum(owner);
    long long minHash = 0, maxHash = 0;
    Teuchos::reduceAll<int, long long>(*comm, Teuchos::REDUCE_MIN, hash, Teuchos::outArg(minHash));
    Teuchos::reduceAll<int, long long>(*comm, Teuchos::REDUCE_MAX, hash, Teuchos::outArg(maxHash));
    TEST_EQUALITY(minHash, maxHash);

    // Without particles the partitioner splits the cells evenly: measure that.
    const std::vector<double> balanced = field == Field::Empty ? std::vector<double>(w.size(), 1.0) : w;
    const double imbalance = nami::imbalance(owner, balanced, size);
    long edges = 0, cut = 0;
    countEdges(grid, owner, edges, cut);
    out << nami::partitionMethodName(method) << " " << Dim << "D " << fieldName(field) << " on " << size
        << " ranks: imbalance " << std::to_string(imbalance) << ", cut " << cut << " of " << edges
        << " neighbour pairs\n";
    TEST_COMPARE(imbalance, <=, 1.05);

    std::vector<int> weightedCells(size, 0);
    for (std::size_t c = 0; c < owner.size(); ++c)
      if (balanced[c] > 0.0) ++weightedCells[owner[c]];
    for (int r = 0; r < size; ++r) TEST_COMPARE(weightedCells[r], >=, 1);

    // A random assignment cuts a fraction 1 - 1/size of the pairs; compact parts far fewer.
    if (size > 1) TEST_COMPARE(cut, <, 0.25 * edges * (1.0 - 1.0 / size));
  }
}
}  // namespace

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

TEUCHOS_UNIT_TEST(CellPartitioner, RejectsBadWeights)
{
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const CellGrid<2> grid = makeGrid<2>();
  TEST_THROW(nami::partitionCells(PartitionMethod::Metis, grid, std::vector<double>(7, 1.0), comm),
             std::invalid_argument);
  std::vector<double> w(grid.numCells(), 1.0);
  w[5] = -1.0;
  TEST_THROW(nami::partitionCells(PartitionMethod::Rcb, grid, w, comm), std::invalid_argument);
}

TEUCHOS_UNIT_TEST(CellPartitioner, NamesRoundTripAndRejectUnknown)
{
  for (PartitionMethod m : {PartitionMethod::Metis, PartitionMethod::Rcb})
    TEST_ASSERT(nami::partitionMethodFromName(nami::partitionMethodName(m)) == m);
  TEST_ASSERT(nami::partitionMethodNames() == std::vector<std::string>({"METIS", "RCB"}));
  std::string message;
  try {
    nami::partitionMethodFromName("ParMETIS");
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  TEST_ASSERT(message.find("\"METIS\"") != std::string::npos && message.find("\"RCB\"") != std::string::npos);
}

TEUCHOS_UNIT_TEST(CellPartitioner, ImbalanceOfHandMadeCase)
{
  const std::vector<int> owner{0, 0, 1, 2};
  const std::vector<double> w{1.0, 2.0, 3.0, 6.0};
  TEST_FLOATING_EQUALITY(nami::imbalance(owner, w, 3), 1.5, 1e-14);  // loads 3 3 6, mean 4
  TEST_FLOATING_EQUALITY(nami::imbalance(owner, w, 4), 2.0, 1e-14);  // loads 3 3 6 0, mean 3
  TEST_FLOATING_EQUALITY(nami::imbalance({0, 1, 1}, {2.0, 1.0, 1.0}, 2), 1.0, 1e-14);
  TEST_EQUALITY_CONST(nami::imbalance({0, 1}, {0.0, 0.0}, 2), 1.0);  // nothing to balance
  TEST_THROW(nami::imbalance({0, 3}, {1.0, 1.0}, 3), std::invalid_argument);
}
