// The scheme registry: EISPH and ISPH are registered, an unknown name is an
// input error listing the registered ones, a second registration of a name
// is refused naming both origins, a library that cannot be loaded is an
// input error naming the parameter, and a scheme registered here (as a
// package outside the tree would) is declared in the schema with its own
// parameter and is what Simulation steps: its factory sees the deck, and the
// run calls initialize() once and advance() once per step.
#include <sstream>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>

#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "schemes/SchemeRegistry.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace {
using namespace nami;

// A scheme that leaves the particles still and counts what is asked of it.
struct Calls {
  int made = 0, initialized = 0, advanced = 0;
  double knob = 0.0;
};
Calls calls;

template <int Dim>
class StillScheme : public Scheme<Dim> {
 public:
  std::string name() const override { return "Still"; }
  void initialize() override { ++calls.initialized; }
  void resume(const SchemeScalars&) override {}
  StepReport advance(double) override
  {
    ++calls.advanced;
    return {};
  }
  std::size_t bytes() const override { return 0; }
  SummaryEntries summary() const override { return {{"still knob", calls.knob}}; }
};

template <int Dim>
std::unique_ptr<Scheme<Dim>> makeStill(const SchemeSetup<Dim>& setup)
{
  ++calls.made;
  const Teuchos::ParameterList& scheme = setup.input.sublist("Scheme");
  calls.knob = scheme.get<double>("Still Knob");
  return std::make_unique<StillScheme<Dim>>();
}

SchemeEntry stillEntry()
{
  SchemeEntry e;
  e.name = "Still";
  e.description = "a test scheme that moves nothing";
  e.declareParameters = [](Teuchos::ParameterList& scheme) {
    addNumber(scheme, "Still Knob", 1.0, 0.0, 10.0, "Still: a parameter of the test scheme");
  };
  e.make2 = makeStill<2>;
  e.make3 = makeStill<3>;
  return e;
}

const SchemeRegistration still(stillEntry());

TEUCHOS_UNIT_TEST(SchemeRegistry, BuiltInSchemesAreRegistered)
{
  const auto names = schemeRegistry().names();
  TEST_EQUALITY(names.size(), 4u);
  TEST_EQUALITY(names[0], "EISPH");
  TEST_EQUALITY(names[1], "ISPH");
  TEST_EQUALITY(names[2], "Still");
  TEST_EQUALITY(names[3], "WCSPH");
  TEST_EQUALITY(schemeRegistry().find("EISPH").origin, "built in");
  TEST_NOTHROW(checkSchemeRegistrations());
}

TEUCHOS_UNIT_TEST(SchemeRegistry, UnknownNameListsTheRegisteredOnes)
{
  try {
    schemeRegistry().find("SPHysics");
    TEST_ASSERT(false);
  } catch (const InputError& e) {
    const std::string what = e.what();
    TEST_ASSERT(what.find("'Nami/Scheme/Name' = 'SPHysics'") != std::string::npos);
    TEST_ASSERT(what.find("accepted: EISPH, ISPH, Still, WCSPH") != std::string::npos);
  }
  // The schema refuses it the same way, before anything is built.
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", std::string("SPHysics"));
  try {
    validateRunInput(input);
    TEST_ASSERT(false);
  } catch (const InputError& e) {
    TEST_ASSERT(std::string(e.what()).find("'EISPH', 'ISPH', 'Still', 'WCSPH', 'None'") != std::string::npos);
  }
}

TEUCHOS_UNIT_TEST(SchemeRegistry, SecondRegistrationOfANameIsRefused)
{
  SchemeRegistry registry;
  SchemeEntry first = stillEntry();
  first.origin = "by libfirst.so";
  registry.add(first);
  SchemeEntry second = stillEntry();
  second.origin = "by libsecond.so";
  try {
    registry.add(second);
    TEST_ASSERT(false);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    TEST_ASSERT(what.find("'Still' registered twice: by libfirst.so and by libsecond.so") != std::string::npos);
  }
  SchemeEntry none = stillEntry();
  none.name = "None";
  TEST_THROW(registry.add(none), std::invalid_argument);
  SchemeEntry half = stillEntry();
  half.name = "Half";
  half.make3 = nullptr;
  TEST_THROW(registry.add(half), std::invalid_argument);
  TEST_EQUALITY(registry.names().size(), 1u);
}

TEUCHOS_UNIT_TEST(SchemeRegistry, UnloadableLibraryNamesTheParameter)
{
  try {
    loadSchemeLibrary("/nonexistent/libnothing.so", "Nami/Run/Scheme Libraries");
    TEST_ASSERT(false);
  } catch (const InputError& e) {
    const std::string what = e.what();
    TEST_ASSERT(what.find("'Nami/Run/Scheme Libraries'") != std::string::npos);
    TEST_ASSERT(what.find("/nonexistent/libnothing.so") != std::string::npos);
  }
}

TEUCHOS_UNIT_TEST(SchemeRegistry, RegisteredSchemeIsDeclaredAndStepped)
{
  // Its parameter is in the schema at its full path, with its range.
  const auto valid = validInput(2);
  TEST_ASSERT(valid->sublist("Scheme").isParameter("Still Knob"));
  Teuchos::ParameterList bad("Nami");
  bad.sublist("Scheme").set("Still Knob", 20.0);
  try {
    validateRunInput(bad);
    TEST_ASSERT(false);
  } catch (const InputError& e) {
    TEST_ASSERT(std::string(e.what()).find("'Nami/Scheme/Still Knob'") != std::string::npos);
  }

  auto comm = Teuchos::DefaultComm<int>::getComm();
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", std::string("Still"));
  input.sublist("Scheme").set("Still Knob", 2.5);
  input.sublist("Scene").set("Particle Spacing", 0.05);
  input.sublist("Time").set("Maximum Steps", 4);
  input.sublist("Output").set("Snapshot Interval", 0.0);
  input.sublist("Output").set("Directory", "scheme_registry_np" + std::to_string(comm->getSize()));
  validateRunInput(input);
  calls = Calls{};
  Simulation<2> sim(comm, input);
  std::ostringstream log;
  sim.run(log);
  TEST_EQUALITY(calls.made, 1);
  TEST_EQUALITY(calls.initialized, 1);
  TEST_EQUALITY(calls.advanced, 4);
  TEST_EQUALITY(calls.knob, 2.5);
  TEST_EQUALITY(sim.scheme()->name(), "Still");
  if (comm->getRank() == 0) TEST_ASSERT(log.str().find("Nami Still, 2D") != std::string::npos);
}

}  // namespace
