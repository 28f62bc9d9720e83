// EISPH holds no matrix and no Krylov vectors: after a few steps of the same
// tank its solver holds exactly one scratch value per owned particle, while
// ISPH holds a matrix with an entry per neighbour pair, and more.
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "neighbors/NeighborList.hpp"
#include "schemes/ProjectionStep.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace {
using namespace nami;

std::size_t solverBytesAfterSteps(const std::string& scheme, std::size_t& pairs, int& owned)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", scheme);
  input.sublist("Time").set("Maximum Steps", 3);
  input.sublist("Output").set("Snapshot Interval", 0.0);
  input.sublist("Output").set("Directory", std::string("scheme_memory_") + scheme);
  validateRunInput(input);  // the default deck: a 2D tank
  Simulation<2> simulation(comm, input);
  std::ostringstream log;
  simulation.run(log);
  pairs = simulation.domain().neighbors().numPairs();
  owned = simulation.particles().numOwned();
  return simulation.projection()->solver().bytes();
}
}  // namespace

TEUCHOS_UNIT_TEST(Schemes, EisphHoldsNoMatrix)
{
  std::size_t pairs = 0;
  int owned = 0;
  const std::size_t eisph = solverBytesAfterSteps("EISPH", pairs, owned);
  const std::size_t isph = solverBytesAfterSteps("ISPH", pairs, owned);
  out << "owned " << owned << ", pairs " << pairs << ": EISPH solver " << eisph << " bytes, ISPH solver " << isph
      << " bytes\n";
  TEST_COMPARE(eisph, <=, owned * sizeof(double));
  // A CRS matrix alone needs a value and a column index per stored entry.
  TEST_COMPARE(isph, >=, (pairs + owned) * (sizeof(double) + sizeof(int)));
}
