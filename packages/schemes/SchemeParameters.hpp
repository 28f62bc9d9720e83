#pragma once
// The "Scheme" input sublist: Scheme/Name, one of the registered schemes
// (SchemeRegistry.hpp) or None, and the parameters each registered scheme
// declares; everything else of a deck stays the same between schemes.
#include <string>

#include <Teuchos_ParameterList.hpp>

namespace nami {

/// Declares Scheme/Name (the registered names and None) and every registered
/// scheme's parameters. Throws InputError when a registration failed.
void declareSchemeParameters(Teuchos::ParameterList& valid);

/// A registered scheme's name, or "None" (no time stepping).
std::string schemeName(const Teuchos::ParameterList& schemeList);

}  // namespace nami
