// The blow-up check (simulation/BlowUpCheck.hpp) on constructed states of a
// tank built by the real scene code, at 1, 2 and 3 ranks; every rank must
// get the same answer, naming the same particle:
//  - a calm state (fluid at rho0, slow, finite) is no blow-up;
//  - a particle faster than the bound, one denser than the bound, or one
//    with a non-finite position, velocity, pressure or density is, named
//    with its ID and the reason;
//  - of several, the most severe (non-finite, then speed, then density)
//    and, among equals, the largest excess is named, wherever it lives;
//  - wall and dummy particles are not checked, and an infinite speed bound
//    (no U_ref) flags no speed.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "simulation/BlowUpCheck.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace {
using namespace nami;

constexpr double rho0 = 1000.0;
const BlowUpBounds bounds{10.0, 1.5 * rho0};
constexpr double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();

/// The default tank at rest: u 0.1 m/s, rho0, P 1e3 Pa on every particle.
struct CalmTank {
  std::unique_ptr<Simulation<2>> sim;
  std::vector<GlobalId> fluid, boundary;  ///< the IDs of each kind, on every rank

  CalmTank()
  {
    Teuchos::ParameterList input("Nami");
    input.sublist("Scheme").set("Name", std::string("None"));
    validateRunInput(input);  // the default tank
    sim = std::make_unique<Simulation<2>>(Teuchos::DefaultComm<int>::getComm(), input);
    auto& particles = sim->particles();
    particles.addField(fields::velocity, 2);
    particles.addField(fields::pressure);
    particles.addField(fields::density);
    const FieldView u = particles.field(fields::velocity), rho = particles.field(fields::density);
    const FieldView p = particles.field(fields::pressure);
    for (int i = 0; i < particles.numOwned(); ++i) {
      u(i, 0) = 0.1;
      rho(i) = rho0;
      p(i) = 1e3;
    }
    // By ID, each ID's kind + 1 from its owner, 0 for IDs the domain does not hold.
    GlobalId largest = 0, end = 0;
    for (int i = 0; i < particles.numOwned(); ++i) largest = std::max(largest, particles.id(i));
    Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_MAX, largest + 1, Teuchos::outArg(end));
    std::vector<double> mine(end, 0.0), kinds(mine.size(), 0.0);
    const ConstFieldView kind = std::as_const(particles).field(fields::kind);
    for (int i = 0; i < particles.numOwned(); ++i) mine[particles.id(i)] = kind(i) + 1.0;
    Teuchos::reduceAll(*particles.comm(), Teuchos::REDUCE_SUM, static_cast<int>(mine.size()), mine.data(),
                       kinds.data());
    for (std::size_t id = 0; id < kinds.size(); ++id)
      if (kinds[id] > 0.0)
        (kinds[id] == static_cast<double>(ParticleKind::Fluid) + 1.0 ? fluid : boundary)
            .push_back(static_cast<GlobalId>(id));
  }

  /// Sets component `c` of field `name` of the particle with this ID, on its owner.
  void set(GlobalId id, const std::string& name, double value, int c = 0)
  {
    auto& particles = sim->particles();
    for (int i = 0; i < particles.numOwned(); ++i)
      if (particles.id(i) == id) particles.field(name)(i, c) = value;
  }

  BlowUp check(const BlowUpBounds& b = bounds) const { return checkForBlowUp(std::as_const(sim->particles()), b); }
};

/// Whether every rank got this answer.
bool sameEverywhere(const Teuchos::Comm<int>& comm, bool found, GlobalId id, const std::string& reason)
{
  const double mine[3] = {found ? 1.0 : 0.0, static_cast<double>(id), static_cast<double>(reason.size())};
  double lo[3], hi[3];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, 3, mine, lo);
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 3, mine, hi);
  return lo[0] == hi[0] && lo[1] == hi[1] && lo[2] == hi[2];
}

bool mentions(const BlowUp& b, const std::string& word)
{
  return b.reason.find(word) != std::string::npos;
}

TEUCHOS_UNIT_TEST(BlowUpCheck, CalmStateIsNoBlowUp)
{
  CalmTank tank;
  const BlowUp b = tank.check();
  TEST_ASSERT(!b.found);
  TEST_EQUALITY_CONST(b.id, -1);
  TEST_COMPARE(tank.fluid.size(), >, 100u);
  TEST_COMPARE(tank.boundary.size(), >, 100u);
}

TEUCHOS_UNIT_TEST(BlowUpCheck, NamesTheFastParticle)
{
  CalmTank tank;
  const GlobalId id = tank.fluid[tank.fluid.size() / 3];
  tank.set(id, fields::velocity, 8.0, 0);
  tank.set(id, fields::velocity, 8.0, 1);  // |u| = 11.3 > 10: only both components together exceed the bound
  const BlowUp b = tank.check();
  out << b.reason << "\n";
  TEST_ASSERT(b.found);
  TEST_EQUALITY(b.id, id);
  TEST_ASSERT(mentions(b, "speed"));
  TEST_ASSERT(sameEverywhere(*tank.sim->particles().comm(), b.found, b.id, b.reason));
  TEST_ASSERT(!tank.check(BlowUpBounds{inf, bounds.maxDensity}).found);  // no speed bound without U_ref
}

TEUCHOS_UNIT_TEST(BlowUpCheck, NamesTheDenseParticle)
{
  CalmTank tank;
  const GlobalId id = tank.fluid.back();
  tank.set(id, fields::density, 1.6 * rho0);
  const BlowUp b = tank.check();
  out << b.reason << "\n";
  TEST_ASSERT(b.found);
  TEST_EQUALITY(b.id, id);
  TEST_ASSERT(mentions(b, "density"));
  TEST_ASSERT(sameEverywhere(*tank.sim->particles().comm(), b.found, b.id, b.reason));
  tank.set(id, fields::density, 1.49 * rho0);
  TEST_ASSERT(!tank.check().found);
}

TEUCHOS_UNIT_TEST(BlowUpCheck, NamesEachNonFiniteValue)
{
  const std::pair<std::string, int> where[] = {
      {fields::position, 1}, {fields::velocity, 0}, {fields::pressure, 0}, {fields::density, 0}};
  for (const auto& [name, component] : where) {
    for (double bad : {nan, inf}) {
      CalmTank tank;
      const GlobalId id = tank.fluid[tank.fluid.size() / 2];
      tank.set(id, name, bad, component);
      const BlowUp b = tank.check();
      out << name << " " << bad << ": " << b.reason << "\n";
      TEST_ASSERT(b.found);
      TEST_EQUALITY(b.id, id);
      TEST_ASSERT(mentions(b, "non-finite"));
      TEST_ASSERT(sameEverywhere(*tank.sim->particles().comm(), b.found, b.id, b.reason));
    }
  }
}

// Particles spread over the tank (so over the ranks at 2 and 3): the worst
// is named whoever owns it.
TEUCHOS_UNIT_TEST(BlowUpCheck, NamesTheWorst)
{
  CalmTank tank;
  const auto& f = tank.fluid;
  const GlobalId dense = f[f.size() / 10], fast = f[f.size() / 2], faster = f[f.size() / 4],
                 broken = f[9 * f.size() / 10];
  tank.set(dense, fields::density, 3.0 * rho0);  // the largest excess, but the least severe
  tank.set(fast, fields::velocity, 12.0);
  tank.set(faster, fields::velocity, -15.0);
  BlowUp b = tank.check();
  TEST_EQUALITY(b.id, faster);  // speed before density, then the larger excess
  TEST_ASSERT(sameEverywhere(*tank.sim->particles().comm(), b.found, b.id, b.reason));
  tank.set(broken, fields::pressure, nan);
  b = tank.check();
  TEST_EQUALITY(b.id, broken);  // non-finite before everything
  TEST_ASSERT(sameEverywhere(*tank.sim->particles().comm(), b.found, b.id, b.reason));
}

TEUCHOS_UNIT_TEST(BlowUpCheck, IgnoresWallsAndDummies)
{
  CalmTank tank;
  const GlobalId wall = tank.boundary[tank.boundary.size() / 2];
  tank.set(wall, fields::pressure, nan);
  tank.set(wall, fields::velocity, 100.0);
  tank.set(wall, fields::density, 10.0 * rho0);
  TEST_ASSERT(!tank.check().found);
}

}  // namespace
