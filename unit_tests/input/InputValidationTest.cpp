// Input validation against a small valid list: each kind of error is caught
// and named by full path, value and what is accepted; all errors come at
// once; defaults are filled in; overrides are typed by the valid list; the
// documented defaults read back as exactly the defaults.
#include <unistd.h>
#include <Teuchos_UnitTestHarness.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>

#include "input/DefaultsWriter.hpp"
#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"

namespace {
using Teuchos::Array;
using Teuchos::ParameterList;

const double inf = std::numeric_limits<double>::infinity();

Array<double> values(std::initializer_list<double> entries)
{
  return Array<double>(entries.begin(), entries.end());
}

ParameterList validList()
{
  ParameterList valid("Nami");
  auto& scene = nami::addSublist(valid, "Scene", "Geometry & initial lattice");
  nami::addNumber(scene, "Particle Spacing", 0.01, 1e-6, 1.0, "Initial lattice spacing dx");
  nami::addEnum(scene, "Kernel", "Wendland C2", {"Cubic Spline", "Wendland C2", "Quintic Spline"}, "Smoothing kernel");
  nami::addPoint(scene, "Lower Corner", values({0.0, -0.1, 0.1 + 0.2}), 3, "Lower corner of the domain");
  nami::addInteger(scene, "Wall Layers", 3, 1, 10, "Layers of wall particles");
  auto& fluid = nami::addSublist(scene, "Fluid", "Fluid properties");
  nami::addNumber(fluid, "Density", 1000.0, 0.0, inf, "Rest density");
  nami::addBool(fluid, "Free Surface", true, "Whether the fluid has a free surface");
  nami::addPointList(scene, "Extra Points", Array<double>(), 2, "Points added to the lattice");
  nami::addString(valid, "Output Prefix", "run <1> & \"a\"", "Prefix -- of output files-");
  auto& solver = nami::addSublist(valid, "Linear Solver", "Passed to Belos");
  solver.set("Maximum Iterations", 400);
  nami::markFreeForm(solver);
  return valid;
}

ParameterList defaults()
{
  ParameterList input("Nami");
  nami::validateInput(input, validList());
  return input;
}

// The message of the InputError that `action` throws; empty if it throws none.
template <class Action>
std::string inputErrorOf(Action action)
{
  try {
    action();
  } catch (const nami::InputError& e) {
    return e.what();
  }
  return "";
}

std::string validationErrorOf(ParameterList input)
{
  return inputErrorOf([&] { nami::validateInput(input, validList()); });
}

void expectContains(const std::string& text, const std::string& part, Teuchos::FancyOStream& out, bool& success)
{
  if (text.find(part) != std::string::npos) return;
  out << "expected '" << part << "' in:\n" << text << "\n";
  success = false;
}

// A file in the temporary directory, removed with the object.
struct TempFile {
  explicit TempFile(const std::string& name, const std::string& text)
      : path((std::filesystem::temp_directory_path() / ("nami_" + std::to_string(getpid()) + "_" + name)).string())
  {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
  std::string path;
};
}  // namespace

TEUCHOS_UNIT_TEST(InputValidation, ValidInputPassesAndDefaultsAreFilled)
{
  ParameterList input("Nami");
  input.sublist("Scene").set("Particle Spacing", 0.02);
  input.sublist("Scene").set("Kernel", std::string("Cubic Spline"));
  nami::validateInput(input, validList());
  const ParameterList& scene = input.sublist("Scene");
  TEST_EQUALITY_CONST(scene.get<double>("Particle Spacing"), 0.02);
  TEST_EQUALITY_CONST(scene.get<std::string>("Kernel"), "Cubic Spline");
  TEST_EQUALITY_CONST(scene.get<int>("Wall Layers"), 3);
  TEST_EQUALITY(scene.get<Array<double>>("Lower Corner"), (values({0.0, -0.1, 0.1 + 0.2})));
  TEST_EQUALITY_CONST(scene.sublist("Fluid").get<double>("Density"), 1000.0);
  TEST_EQUALITY_CONST(scene.sublist("Fluid").get<bool>("Free Surface"), true);
  TEST_EQUALITY_CONST(input.get<std::string>("Output Prefix"), "run <1> & \"a\"");
  TEST_EQUALITY_CONST(input.sublist("Linear Solver").get<int>("Maximum Iterations"), 400);
}

TEUCHOS_UNIT_TEST(InputValidation, UnknownNameListsAcceptedNames)
{
  ParameterList input("Nami");
  input.sublist("Scene").set("Partcle Spacing", 0.02);
  const std::string message = validationErrorOf(input);
  expectContains(message, "unknown parameter 'Nami/Scene/Partcle Spacing'", out, success);
  expectContains(message, "did you mean 'Particle Spacing'?", out, success);
  expectContains(message,
                 "accepted in 'Nami/Scene': 'Particle Spacing', 'Kernel', 'Lower Corner', 'Wall Layers', "
                 "'Fluid'",
                 out, success);

  ParameterList sublist("Nami");
  sublist.sublist("Scenery");
  const std::string sublistMessage = validationErrorOf(sublist);
  expectContains(sublistMessage, "unknown sublist 'Nami/Scenery'", out, success);
  expectContains(sublistMessage, "'Scene', 'Output Prefix', 'Linear Solver'", out, success);
}

TEUCHOS_UNIT_TEST(InputValidation, WrongTypeNamesExpectedAndGiven)
{
  ParameterList text("Nami");
  text.sublist("Scene").set("Particle Spacing", std::string("abc"));
  expectContains(validationErrorOf(text),
                 "wrong type for 'Nami/Scene/Particle Spacing': expected double, given string 'abc'", out, success);

  ParameterList parameterForSublist("Nami");
  parameterForSublist.set("Scene", 3);
  expectContains(validationErrorOf(parameterForSublist),
                 "wrong type for 'Nami/Scene': expected a sublist, given int '3'", out, success);

  ParameterList sublistForParameter("Nami");
  sublistForParameter.sublist("Scene").sublist("Particle Spacing");
  expectContains(validationErrorOf(sublistForParameter),
                 "wrong type for 'Nami/Scene/Particle Spacing': expected double, given a sublist", out, success);

  ParameterList doubleForInt("Nami");  // only int -> double is converted
  doubleForInt.sublist("Scene").set("Wall Layers", 2.0);
  expectContains(validationErrorOf(doubleForInt),
                 "wrong type for 'Nami/Scene/Wall Layers': expected int, given double '2'", out, success);
}

TEUCHOS_UNIT_TEST(InputValidation, BadEnumValueListsAcceptedStrings)
{
  ParameterList input("Nami");
  input.sublist("Scene").set("Kernel", std::string("Gaussian"));
  expectContains(validationErrorOf(input),
                 "bad value 'Gaussian' for 'Nami/Scene/Kernel'; accepted: 'Cubic Spline', 'Wendland C2', "
                 "'Quintic Spline'",
                 out, success);
}

TEUCHOS_UNIT_TEST(InputValidation, OutOfRangeNumberNamesRange)
{
  ParameterList tooLarge("Nami");
  tooLarge.sublist("Scene").set("Particle Spacing", 2.5);
  expectContains(validationErrorOf(tooLarge),
                 "out-of-range value 2.5 for 'Nami/Scene/Particle Spacing'; accepted: numbers in [1e-06, 1]", out,
                 success);

  ParameterList negative("Nami");
  negative.sublist("Scene").sublist("Fluid").set("Density", -1.0);
  expectContains(validationErrorOf(negative),
                 "out-of-range value -1 for 'Nami/Scene/Fluid/Density'; accepted: numbers in [0, inf)", out, success);

  ParameterList notANumber("Nami");
  notANumber.sublist("Scene").sublist("Fluid").set("Density", std::nan(""));
  expectContains(validationErrorOf(notANumber), "out-of-range value nan for 'Nami/Scene/Fluid/Density'", out, success);

  ParameterList integer("Nami");
  integer.sublist("Scene").set("Wall Layers", 11);
  expectContains(validationErrorOf(integer),
                 "out-of-range value 11 for 'Nami/Scene/Wall Layers'; accepted: integers in [1, 10]", out, success);
}

TEUCHOS_UNIT_TEST(InputValidation, WrongPointLengthNamesLength)
{
  ParameterList input("Nami");
  input.sublist("Scene").set("Lower Corner", values({0.0, 0.5}));
  expectContains(validationErrorOf(input),
                 "wrong length for 'Nami/Scene/Lower Corner': given 2 values {0,0.5}; accepted: exactly 3 numbers", out,
                 success);
}

TEUCHOS_UNIT_TEST(InputValidation, PointListTakesWholePointsOnly)
{
  for (const auto& accepted : {Array<double>(), values({1.0, 2.0}), values({1.0, 2.0, 3.0, 4.0})}) {
    ParameterList input("Nami");
    input.sublist("Scene").set("Extra Points", accepted);
    TEST_EQUALITY_CONST(validationErrorOf(input), "");
  }
  ParameterList input("Nami");
  input.sublist("Scene").set("Extra Points", values({1.0, 2.0, 3.0}));
  expectContains(validationErrorOf(input),
                 "wrong length for 'Nami/Scene/Extra Points': given 3 values {1,2,3}; accepted: a multiple of 2 "
                 "numbers (2 per point)",
                 out, success);
}

TEUCHOS_UNIT_TEST(InputValidation, AllErrorsAreReportedAtOnceAndInputIsLeftAlone)
{
  ParameterList input("Nami");
  input.sublist("Scene").set("Partcle Spacing", 0.02);
  input.sublist("Scene").set("Kernel", std::string("Gaussian"));
  input.sublist("Scene").set("Lower Corner", values({0.0}));
  input.sublist("Scene").sublist("Fluid").set("Density", -1.0);
  input.set("Output Prefix", 7);
  const ParameterList given = input;
  try {
    nami::validateInput(input, validList());
    success = false;
  } catch (const nami::InputError& e) {
    TEST_EQUALITY(e.problems().size(), 5u);
    const std::string message = e.what();
    TEST_EQUALITY(std::count(message.begin(), message.end(), '\n'), 4);
    for (const char* path : {"Nami/Scene/Partcle Spacing", "Nami/Scene/Kernel", "Nami/Scene/Lower Corner",
                             "Nami/Scene/Fluid/Density", "Nami/Output Prefix"})
      expectContains(message, path, out, success);
  }
  TEST_ASSERT(Teuchos::haveSameValues(input, given));
}

TEUCHOS_UNIT_TEST(InputValidation, IntIsAcceptedForDouble)
{
  ParameterList input("Nami");
  input.sublist("Scene").set("Particle Spacing", 1);
  input.sublist("Scene").sublist("Fluid").set("Density", 998);
  nami::validateInput(input, validList());
  TEST_ASSERT(input.sublist("Scene").isType<double>("Particle Spacing"));
  TEST_EQUALITY_CONST(input.sublist("Scene").get<double>("Particle Spacing"), 1.0);
  TEST_EQUALITY_CONST(input.sublist("Scene").sublist("Fluid").get<double>("Density"), 998.0);

  ParameterList outOfRange("Nami");  // the converted value is range-checked
  outOfRange.sublist("Scene").set("Particle Spacing", 2);
  expectContains(validationErrorOf(outOfRange), "out-of-range value 2 for 'Nami/Scene/Particle Spacing'", out, success);
}

TEUCHOS_UNIT_TEST(InputValidation, FreeFormSublistPassesThroughUntouched)
{
  ParameterList input("Nami");
  ParameterList& solver = input.sublist("Linear Solver");
  solver.set("Solver Type", std::string("GMRES"));
  solver.set("Convergence Tolerance", 1e-8);
  solver.sublist("Preconditioner").set("Anything", values({1.0}));
  const ParameterList given = solver;
  nami::validateInput(input, validList());
  TEST_ASSERT(Teuchos::haveSameValues(input.sublist("Linear Solver"), given));
  TEST_ASSERT(!input.sublist("Linear Solver").isParameter("Maximum Iterations"));
}

TEUCHOS_UNIT_TEST(InputValidation, OverrideSetsTypedValues)
{
  const ParameterList valid = validList();
  ParameterList input("Nami");
  nami::applyOverride(input, valid, "Scene/Particle Spacing=0.005");
  nami::applyOverride(input, valid, "Output Prefix = dam break");
  nami::applyOverride(input, valid, "Scene/Lower Corner={-1, 0,2.5}");
  nami::applyOverride(input, valid, "Scene/Wall Layers=4");
  nami::applyOverride(input, valid, "Scene/Fluid/Free Surface=false");
  nami::applyOverride(input, valid, "Linear Solver/Maximum Iterations=500");
  nami::validateInput(input, valid);
  TEST_EQUALITY_CONST(input.sublist("Scene").get<double>("Particle Spacing"), 0.005);
  TEST_EQUALITY_CONST(input.get<std::string>("Output Prefix"), "dam break");
  TEST_EQUALITY(input.sublist("Scene").get<Array<double>>("Lower Corner"), (values({-1.0, 0.0, 2.5})));
  TEST_EQUALITY_CONST(input.sublist("Scene").get<int>("Wall Layers"), 4);
  TEST_EQUALITY_CONST(input.sublist("Scene").sublist("Fluid").get<bool>("Free Surface"), false);
  TEST_EQUALITY_CONST(input.sublist("Linear Solver").get<int>("Maximum Iterations"), 500);

  ParameterList outOfRange("Nami");  // ranges are checked by the validation that follows
  nami::applyOverride(outOfRange, valid, "Scene/Particle Spacing=5");
  expectContains(validationErrorOf(outOfRange), "out-of-range value 5 for 'Nami/Scene/Particle Spacing'", out, success);
}

TEUCHOS_UNIT_TEST(InputValidation, OverrideRejectsUnknownPathAndUnreadableValue)
{
  const ParameterList valid = validList();
  ParameterList input("Nami");
  const auto overrideError = [&](const std::string& assignment) {
    return inputErrorOf([&] { nami::applyOverride(input, valid, assignment); });
  };
  const std::string unknown = overrideError("Scene/Partcle Spacing=0.1");
  expectContains(unknown, "unknown parameter 'Nami/Scene/Partcle Spacing'", out, success);
  expectContains(unknown, "'Particle Spacing', 'Kernel', 'Lower Corner'", out, success);
  expectContains(overrideError("Scen/Kernel=Cubic Spline"), "unknown sublist 'Nami/Scen'", out, success);
  expectContains(overrideError("Scene/Particle Spacing=abc"),
                 "cannot read 'abc' as double for 'Nami/Scene/Particle Spacing'; accepted: numbers in [1e-06, 1]", out,
                 success);
  expectContains(overrideError("Scene/Lower Corner={0,0,x}"),
                 "cannot read '{0,0,x}' as Array(double) for 'Nami/Scene/Lower Corner'", out, success);
  expectContains(overrideError("Scene/Wall Layers=2.5"), "cannot read '2.5' as int", out, success);
  expectContains(overrideError("Scene/Fluid/Free Surface=maybe"), "cannot read 'maybe' as bool", out, success);
  expectContains(overrideError("Scene=1"), "'Nami/Scene': it is a sublist", out, success);
  expectContains(overrideError("Scene/Particle Spacing/x=1"), "'Nami/Scene/Particle Spacing': it is a parameter", out,
                 success);
  expectContains(overrideError("Linear Solver/Restarts=5"), "'Nami/Linear Solver/Restarts'", out, success);
  expectContains(overrideError("Scene/Particle Spacing"), "malformed override 'Scene/Particle Spacing'", out, success);
  TEST_EQUALITY_CONST(input.numParams(), 0);  // a rejected override changes nothing
}

TEUCHOS_UNIT_TEST(InputValidation, DocumentedDefaultsReadBackAsTheDefaults)
{
  std::ostringstream xml;
  nami::writeDocumentedDefaults(xml, validList());
  out << xml.str();
  expectContains(xml.str(), "<!-- Initial lattice spacing dx; accepted: numbers in [1e-06, 1] -->", out, success);
  expectContains(xml.str(), "accepted: 'Cubic Spline', 'Wendland C2', 'Quintic Spline'", out, success);
  expectContains(xml.str(), "value=\"{0,-0.1,0.30000000000000004}\"", out, success);
  expectContains(xml.str(), "value=\"run &lt;1&gt; &amp; &quot;a&quot;\"", out, success);
  expectContains(xml.str(), "<!-- Passed to Belos; free-form, passed on unvalidated -->", out, success);
  expectContains(xml.str(), "accepted: a multiple of 2 numbers (2 per point)", out, success);
  const TempFile file("defaults.xml", xml.str());
  const auto input = nami::readInputFile(file.path);
  const ParameterList read = *input;
  nami::validateInput(*input, validList());
  TEST_ASSERT(Teuchos::haveSameValues(*input, read));  // validation had nothing to add or convert
  TEST_ASSERT(Teuchos::haveSameValues(*input, defaults()));
}

TEUCHOS_UNIT_TEST(InputValidation, UnreadableFilesNameTheFile)
{
  const std::string missing = (std::filesystem::temp_directory_path() / "nami_no_such_input.xml").string();
  expectContains(inputErrorOf([&] { nami::readInputFile(missing); }), "input file '" + missing + "': cannot open it",
                 out, success);

  const TempFile malformed("malformed.xml",
                           "<ParameterList name=\"Nami\">\n  <Parameter name=\"x\" type=\"int\" "
                           "value=\"1\">\n</ParameterList>\n");
  const std::string malformedMessage = inputErrorOf([&] { nami::readInputFile(malformed.path); });
  expectContains(malformedMessage, "input file '" + malformed.path + "': XML parse error", out, success);

  const TempFile typo("typo.xml",
                      "<ParameterList name=\"Nami\"><ParameterList name=\"Scene\">"
                      "<Parameter name=\"Particle Spacing\" type=\"double\" value=\"0.O1\"/>"
                      "<Parameter name=\"Kernel\" type=\"string\" value=\"Cubic Spline\"/>"
                      "<Parameter name=\"Kernel\" type=\"string\" value=\"Wendland C2\"/>"
                      "</ParameterList></ParameterList>\n");
  const std::string typoMessage = inputErrorOf([&] { nami::readInputFile(typo.path); });
  expectContains(typoMessage,
                 "input file '" + typo.path +
                     "': value '0.O1' of 'Nami/Scene/Particle Spacing' is not a "
                     "valid double",
                 out, success);
  expectContains(typoMessage, "'Nami/Scene/Kernel' is given more than once", out, success);
}
