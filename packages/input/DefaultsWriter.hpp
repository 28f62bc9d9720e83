#pragma once
// Writes every default of a valid list as a complete Teuchos XML input, each
// parameter and sublist preceded by a comment with its doc string and what it
// accepts: the documented starting point of a user's input. readInputFile
// reads it back and validateInput accepts it unchanged, with the same values.
#include <Teuchos_ParameterList.hpp>
#include <ostream>
#include <string>

namespace nami {

void writeDocumentedDefaults(std::ostream& out, const Teuchos::ParameterList& valid,
                             const std::string& rootName = "Nami");

}  // namespace nami
