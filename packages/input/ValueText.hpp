#pragma once
// Text forms of parameter values, shared by validation messages, the defaults
// writer and command-line overrides. Numbers are written in their shortest
// form that reads back as the same double, so that a written input
// reproduces the defaults exactly; reading is strict, since Teuchos' XML
// reader turns "0.O1" into 0 without complaint.
#include <Teuchos_ParameterEntry.hpp>
#include <optional>
#include <string>

namespace nami {

/// `text` without leading and trailing blanks.
std::string trimmed(const std::string& text);

/// Shortest text that reads back as exactly `value`; "inf", "-inf", "nan" for those.
std::string numberText(double value);

/// A value as written in a Teuchos XML value attribute: double, int, bool,
/// string, and Array(double) as {x,y,z}; other types in Teuchos' stream form.
std::string valueText(const Teuchos::any& value);

/// What an entry of a valid list accepts, for messages and documentation:
/// the enum strings, the range, the point length, true or false; empty where
/// any value of the entry's type is accepted.
std::string acceptedText(const Teuchos::ParameterEntry& validEntry);

/// Reads `text` (surrounding blanks ignored) as a value of the Teuchos XML type
/// `typeName`: double, int, bool (true/false/yes/no/1/0, any case, as Teuchos'
/// XML reader), string, Array(double) as {x,y,z} with finite entries,
/// Array(string) as {a, b} (entries trimmed, none empty). Nothing
/// if the text is not such a value or the type is another one.
std::optional<Teuchos::any> parseValue(const std::string& text, const std::string& typeName);

}  // namespace nami
