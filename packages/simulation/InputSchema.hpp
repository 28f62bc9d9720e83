#pragma once
// The complete input of a Nami run: every component's declared parameters
// under one root, and the one function that turns an XML file plus
// command-line overrides into a validated input (or an InputError).
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

namespace nami {

/// The valid list of a run in `dim` dimensions (corners have `dim` entries).
Teuchos::RCP<Teuchos::ParameterList> validInput(int dim);

/// Reads, overrides ("Path/To/Param=value") and validates; throws InputError
/// listing every problem before anything is built.
Teuchos::RCP<Teuchos::ParameterList> loadInput(const std::string& path, const std::vector<std::string>& overrides);

/// Validates an input already in memory (same rules as loadInput).
void validateRunInput(Teuchos::ParameterList& input);

}  // namespace nami
