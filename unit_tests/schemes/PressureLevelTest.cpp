// removeMeanPressure (schemes/PressureLevel.hpp), the pressure level of a
// periodic box, on a periodic lattice block built by the real scene code
// with unequal masses and pressures that depend on the particle ID, at 1, 2
// and 3 ranks:
//  - every pressure loses the same constant, the mass-weighted mean of the
//    owned pressures (summed here apart), so the mean is 0 afterwards, to
//    rounding; an unweighted mean would miss by far more (checked);
//  - the ghosts are exact copies of their owners afterwards;
//  - the result is the same to the bit on one rank as on several.
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "common/IdHash.hpp"
#include "schemes/PressureLevel.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace {
using namespace nami;
using namespace nami::testing;
using CommPtr = Teuchos::RCP<const Teuchos::Comm<int>>;

double pressureOf(GlobalId id)
{
  return 2e3 * (1.0 + hashToUnit(2 * id));
}
double massFactorOf(GlobalId id)
{
  return 0.5 + hashToUnit(2 * id);  // heavier where the pressure is higher: the weighting shows
}

/// A periodic 2D lattice block whose particle of ID k has the pressure
/// pressureOf(k) and the lattice mass times massFactorOf(k), ghosts included.
std::unique_ptr<Simulation<2>> makeBlock(const CommPtr& comm)
{
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", std::string("None"));
  input.sublist("Scene").set("Type", std::string("Block"));
  input.sublist("Scene").set("Particle Spacing", 0.02);
  input.sublist("Domain").set("Lower Corner", Teuchos::Array<double>(2, 0.0));
  input.sublist("Domain").set("Upper Corner", Teuchos::Array<double>(2, 1.0));
  input.sublist("Domain").set("Periodic Axes", std::string("XY"));
  validateRunInput(input);  // the default Block: the unit square
  auto sim = std::make_unique<Simulation<2>>(comm, input);
  auto& particles = sim->particles();
  particles.addField(fields::pressure);
  const FieldView p = particles.field(fields::pressure);
  const FieldView m = particles.field(fields::mass);
  for (int i = 0; i < particles.numOwned(); ++i) {
    p(i) = pressureOf(particles.id(i));
    m(i) *= massFactorOf(particles.id(i));
  }
  sim->domain().updateGhosts({fields::pressure, fields::mass});
  return sim;
}

/// Every particle's pressure by ID, on every rank.
std::vector<double> pressuresById(const ParticleSet<2>& particles)
{
  std::vector<double> mine(particles.numGlobal(), 0.0), all(mine.size(), 0.0);
  const ConstFieldView p = particles.field(fields::pressure);
  for (int i = 0; i < particles.numOwned(); ++i) mine[particles.id(i)] = p(i);
  // Each ID is owned once and the rest are zeros, so the sum is an exact gather.
  Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, static_cast<int>(mine.size()), mine.data(), all.data());
  return all;
}

TEUCHOS_UNIT_TEST(PressureLevel, RemovesTheMassWeightedMean)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto sim = makeBlock(comm);
  auto& particles = sim->particles();
  const ConstFieldView m = std::as_const(particles).field(fields::mass);
  double sums[3] = {0.0, 0.0, 0.0}, all[3];  // sum m P, sum m, sum P
  for (int i = 0; i < particles.numOwned(); ++i) {
    sums[0] += m(i) * pressureOf(particles.id(i));
    sums[1] += m(i);
    sums[2] += pressureOf(particles.id(i));
  }
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, 3, sums, all);
  const double mean = all[0] / all[1], unweighted = all[2] / static_cast<double>(particles.numGlobal());

  removeMeanPressure(particles);

  const ConstFieldView p = std::as_const(particles).field(fields::pressure);
  double worst = 0.0, after[2] = {0.0, 0.0}, afterAll[2];
  for (int i = 0; i < particles.numOwned(); ++i) {
    worst = std::max(worst, std::abs(p(i) - (pressureOf(particles.id(i)) - mean)));
    after[0] += m(i) * p(i);
    after[1] += m(i);
  }
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, 2, after, afterAll);
  double worstAll = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, worst, Teuchos::outArg(worstAll));
  // Ghosts: what a refresh from their owners would write there, to the bit.
  std::vector<double> ghosts(p.data + particles.numOwned(), p.data + particles.numLocal());
  sim->domain().updateGhosts({fields::pressure});
  int differ = 0;
  for (int g = 0; g < particles.numGhosts(); ++g)
    if (std::memcmp(&ghosts[g], &p(particles.numOwned() + g), sizeof(double)) != 0) ++differ;
  int differAll = 0, ghostsAll = 0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, differ, Teuchos::outArg(differAll));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, particles.numGhosts(), Teuchos::outArg(ghostsAll));
  out << particles.numGlobal() << " particles, " << ghostsAll << " ghosts: weighted mean " << mean << " Pa (unweighted "
      << unweighted << "), largest |P - (P0 - mean)| " << worstAll << " Pa, mean after " << afterAll[0] / afterAll[1]
      << " Pa; ghosts differing from their owners " << differAll << "\n";
  // Rounding of a mean of n values up to 4e3 Pa, two ways: at most n eps 4e3 Pa.
  const double rounding = static_cast<double>(particles.numGlobal()) * std::numeric_limits<double>::epsilon() * 4e3;
  TEST_COMPARE(std::abs(mean - unweighted), >, 100.0);  // the weighting matters here
  TEST_COMPARE(worstAll, <=, rounding);
  TEST_COMPARE(std::abs(afterAll[0] / afterAll[1]), <=, rounding);
  if (comm->getSize() > 1) TEST_COMPARE(ghostsAll, >, 0);  // one rank's periodic images are no ghosts
  TEST_EQUALITY_CONST(differAll, 0);
}

TEUCHOS_UNIT_TEST(PressureLevel, BitwiseAcrossRankCounts)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  auto sim = makeBlock(comm);
  removeMeanPressure(sim->particles());
  const std::vector<double> distributed = pressuresById(sim->particles());
  auto alone = comm->split(comm->getRank() == 0 ? 0 : 1, comm->getRank());
  std::vector<double> serial(distributed.size(), 0.0);
  if (comm->getRank() == 0) {
    auto one = makeBlock(alone);
    removeMeanPressure(one->particles());
    serial = pressuresById(one->particles());
  }
  Teuchos::broadcast(*comm, 0, static_cast<int>(serial.size()), serial.data());
  int differ = 0;
  for (std::size_t k = 0; k < serial.size(); ++k)
    if (std::memcmp(&serial[k], &distributed[k], sizeof(double)) != 0) ++differ;
  out << comm->getSize() << " rank(s): pressures differing from one rank's " << differ << " of " << serial.size()
      << "\n";
  TEST_EQUALITY_CONST(differ, 0);
}

}  // namespace
