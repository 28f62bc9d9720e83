#pragma once
// The "Scheme" input sublist: which pressure scheme (EISPH or ISPH) and its
// knobs; everything else of a deck stays the same between the two.
#include <memory>

#include <Teuchos_ParameterList.hpp>

#include "schemes/ProjectionStep.hpp"

namespace nami {

void declareSchemeParameters(Teuchos::ParameterList& valid);

/// "None" (no time stepping), "EISPH" or "ISPH".
std::string schemeName(const Teuchos::ParameterList& schemeList);

/// The pressure solver named in a validated "Scheme" sublist.
template <int Dim>
std::unique_ptr<PressureSolver<Dim>> makePressureSolver(const Teuchos::ParameterList& schemeList);

}  // namespace nami
