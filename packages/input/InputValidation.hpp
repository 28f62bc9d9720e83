#pragma once
// A run's input is one Teuchos ParameterList XML file. It is checked against
// the parameters the components declare (ParameterSpec.hpp) before anything
// is allocated, and every problem is reported at once, each by its full path
// ("Nami/Scene/Particle Spacing"), so that a user fixes the input in one go.
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace nami {

/// A problem with the user's input; what() holds the problems, one per line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& problem);
  explicit InputError(const std::vector<std::string>& problems);

  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Checks `input` against `valid` and throws InputError listing every unknown
/// name, wrong type, rejected enum value, out-of-range number and wrong point
/// length. An int is accepted where a double is declared. Only once the whole
/// input is valid is it completed: ints given for doubles become doubles, and
/// missing parameters and sublists get the defaults of `valid`. Free-form
/// sublists are kept as given, or copied from `valid` when missing. `rootName`
/// begins every path in the messages.
void validateInput(Teuchos::ParameterList& input, const Teuchos::ParameterList& valid,
                   const std::string& rootName = "Nami");

/// Reads a Teuchos XML input file. A missing or unreadable file, malformed
/// XML, a parameter given twice in one list, or a number that does not read
/// as its declared type (Teuchos would make "0.O1" 0) throws InputError
/// naming the file.
Teuchos::RCP<Teuchos::ParameterList> readInputFile(const std::string& path);

/// Applies a command-line assignment "Scene/Particle Spacing=0.01" (path
/// relative to the root, "/" between names) to `input`, reading the value as
/// the type `valid` declares there: double, int, bool, string, or
/// Array(double) as {0,0,1}. Inside a free-form sublist the type is that of
/// the existing default or input value. Throws InputError for an unknown path
/// or an unreadable value; ranges and enum values are checked by validateInput,
/// so apply overrides before validating.
void applyOverride(Teuchos::ParameterList& input, const Teuchos::ParameterList& valid, const std::string& assignment,
                   const std::string& rootName = "Nami");

}  // namespace nami
