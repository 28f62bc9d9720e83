#include "schemes/SchemeParameters.hpp"

#include "input/ParameterSpec.hpp"
#include "schemes/SchemeRegistry.hpp"

namespace nami {

void declareSchemeParameters(Teuchos::ParameterList& valid)
{
  checkSchemeRegistrations();
  const SchemeRegistry& registry = schemeRegistry();
  auto& scheme = addSublist(valid, "Scheme", "The SPH scheme (seed section 2), one of the registered schemes");
  std::vector<std::string> accepted = registry.names();
  std::string doc;
  for (const auto& name : accepted) doc += name + ": " + registry.find(name).description + "; ";
  doc += "None: no time stepping (set-up and statistics only)";
  accepted.push_back("None");
  const std::string defaultName = registry.contains("EISPH") ? "EISPH" : accepted.front();
  addEnum(scheme, "Name", defaultName, accepted, doc);
  for (const auto& name : registry.names()) registry.find(name).declareParameters(scheme);
}

std::string schemeName(const Teuchos::ParameterList& schemeList)
{
  return schemeList.get<std::string>("Name");
}

}  // namespace nami
