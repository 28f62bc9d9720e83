#include "simulation/InputSchema.hpp"

#include "core/KernelParameters.hpp"
#include "input/InputValidation.hpp"
#include "input/ParameterSpec.hpp"
#include "neighbors/DomainParameters.hpp"
#include "partition/PartitionParameters.hpp"
#include "scene/SceneParameters.hpp"
#include "schemes/SchemeParameters.hpp"
#include "schemes/SchemeRegistry.hpp"
#include "simulation/BoundaryParameters.hpp"
#include "simulation/RunParameters.hpp"

namespace nami {

namespace {
const char* dimensionName = "Dimension";
const std::string rootName = "Nami";

// The dimension decides the shape of the rest of the schema, so it is read
// (and checked) first.
int dimensionOf(const Teuchos::ParameterList& input)
{
  if (!input.isParameter(dimensionName)) return 2;
  if (!input.isType<int>(dimensionName))
    throw InputError("parameter 'Nami/Dimension' must be an int (2 or 3), got type '" +
                     input.getEntry(dimensionName).getAny().typeName() + "'");
  const int dim = input.get<int>(dimensionName);
  if (dim != 2 && dim != 3)
    throw InputError("parameter 'Nami/Dimension' = " + std::to_string(dim) + " is not accepted; accepted: 2, 3");
  return dim;
}

// The libraries of Run/Scheme Libraries (from the deck, or an override) are
// loaded first: the schemes they register belong to the schema.
void loadSchemeLibraries(Teuchos::ParameterList& input, const std::vector<std::string>& overrides)
{
  const std::string parameter = "Run/Scheme Libraries";
  for (const auto& assignment : overrides)
    if (assignment.rfind(parameter + "=", 0) == 0) applyOverride(input, *validInput(dimensionOf(input)), assignment);
  if (!input.isSublist("Run") || !input.sublist("Run").isParameter("Scheme Libraries")) return;
  const auto& run = input.sublist("Run");
  if (!run.isType<Teuchos::Array<std::string>>("Scheme Libraries"))
    throw InputError("parameter 'Nami/" + parameter + "' must be an Array(string) of library paths, got type '" +
                     run.getEntry("Scheme Libraries").getAny().typeName() + "'");
  for (const auto& path : run.get<Teuchos::Array<std::string>>("Scheme Libraries"))
    loadSchemeLibrary(path, "Nami/" + parameter);
}
}  // namespace

Teuchos::RCP<Teuchos::ParameterList> validInput(int dim)
{
  auto valid = Teuchos::rcp(new Teuchos::ParameterList(rootName));
  addInteger(*valid, dimensionName, dim, 2, 3, "Spatial dimension of the run");
  declareSceneParameters(*valid, dim);
  declareKernelParameters(*valid);
  declareDomainParameters(*valid, dim);
  declarePartitionParameters(*valid);
  declareSchemeParameters(*valid);
  declareRunParameters(*valid, dim);
  declareBoundaryParameters(*valid, dim);
  return valid;
}

void validateRunInput(Teuchos::ParameterList& input)
{
  validateInput(input, *validInput(dimensionOf(input)));
}

Teuchos::RCP<Teuchos::ParameterList> loadInput(const std::string& path, const std::vector<std::string>& overrides)
{
  auto input = readInputFile(path);
  if (input->name() != rootName)
    throw InputError("input file '" + path + "': the root ParameterList is named '" + input->name() + "'; accepted: '" +
                     rootName + "'");
  // A "Dimension=3" override changes the schema the others are read against.
  for (const auto& assignment : overrides)
    if (assignment.rfind(std::string(dimensionName) + "=", 0) == 0) applyOverride(*input, *validInput(2), assignment);
  loadSchemeLibraries(*input, overrides);
  const auto valid = validInput(dimensionOf(*input));
  for (const auto& assignment : overrides) applyOverride(*input, *valid, assignment);
  validateInput(*input, *valid);
  return input;
}

}  // namespace nami
