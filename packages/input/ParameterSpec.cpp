#include "input/ParameterSpec.hpp"

#include <Teuchos_ParameterListExceptions.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "input/PointValidator.hpp"

namespace nami {
namespace {

void requireDefault(bool accepted, const std::string& name, const std::string& why)
{
  if (!accepted) throw std::invalid_argument("declaring parameter '" + name + "': " + why);
}

}  // namespace

void addEnum(Teuchos::ParameterList& list, const std::string& name, const std::string& defaultValue,
             const std::vector<std::string>& accepted, const std::string& doc)
{
  requireDefault(std::find(accepted.begin(), accepted.end(), defaultValue) != accepted.end(), name,
                 "default '" + defaultValue + "' is not among the accepted values");
  const Teuchos::Array<std::string> values(accepted.begin(), accepted.end());
  list.set(name, defaultValue, doc, Teuchos::rcp(new Teuchos::StringValidator(values)));
}

void addNumber(Teuchos::ParameterList& list, const std::string& name, double defaultValue, double min, double max,
               const std::string& doc)
{
  requireDefault(defaultValue >= min && defaultValue <= max, name, "default outside [min, max]");
  list.set(name, defaultValue, doc, Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>(min, max)));
}

void addInteger(Teuchos::ParameterList& list, const std::string& name, int defaultValue, int min, int max,
                const std::string& doc)
{
  requireDefault(defaultValue >= min && defaultValue <= max, name, "default outside [min, max]");
  list.set(name, defaultValue, doc, Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>(min, max)));
}

void addBool(Teuchos::ParameterList& list, const std::string& name, bool defaultValue, const std::string& doc)
{
  list.set(name, defaultValue, doc);
}

void addString(Teuchos::ParameterList& list, const std::string& name, const std::string& defaultValue,
               const std::string& doc)
{
  list.set(name, defaultValue, doc);
}

void addPoint(Teuchos::ParameterList& list, const std::string& name, const Teuchos::Array<double>& defaultValue,
              int size, const std::string& doc)
{
  requireDefault(defaultValue.size() == size, name, "default does not have " + std::to_string(size) + " entries");
  // Teuchos' XML reader cannot read inf or nan inside an array back.
  requireDefault(std::all_of(defaultValue.begin(), defaultValue.end(), [](double x) { return std::isfinite(x); }), name,
                 "default has a non-finite entry");
  list.set(name, defaultValue, doc, Teuchos::rcp(new PointValidator(size)));
}

void addPointList(Teuchos::ParameterList& list, const std::string& name, const Teuchos::Array<double>& defaultValue,
                  int size, const std::string& doc)
{
  auto validator = Teuchos::rcp(new PointValidator(size, true));
  requireDefault(validator->acceptsLength(defaultValue.size()), name,
                 "default does not have a multiple of " + std::to_string(size) + " entries");
  requireDefault(std::all_of(defaultValue.begin(), defaultValue.end(), [](double x) { return std::isfinite(x); }), name,
                 "default has a non-finite entry");
  list.set(name, defaultValue, doc, validator);
}

Teuchos::ParameterList& addSublist(Teuchos::ParameterList& list, const std::string& name, const std::string& doc)
{
  return list.sublist(name, false, doc);
}

void markFreeForm(Teuchos::ParameterList& sublist)
{
  sublist.disableRecursiveValidation();
}

bool isFreeForm(const Teuchos::ParameterList& validSublist)
{
  // Teuchos keeps the flag private, but validateParameters honours it by not
  // descending into such a sublist: a name the sublist does not declare
  // passes exactly when the sublist is free-form.
  std::string probe = "?";
  while (validSublist.isParameter(probe)) probe += "?";
  Teuchos::ParameterList valid, input;
  valid.set("sublist", validSublist);
  input.sublist("sublist").set(probe, 0);
  try {
    input.validateParameters(valid);
    return true;
  } catch (const Teuchos::Exceptions::InvalidParameter&) {
    return false;
  }
}

}  // namespace nami
