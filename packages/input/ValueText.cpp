#include "input/ValueText.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "input/PointValidator.hpp"

namespace nami {
namespace {

std::string boundText(double value)
{
  return numberText(value);
}
std::string boundText(int value)
{
  return std::to_string(value);
}

// "[0, 1]", "[0, inf)", "(-inf, 1]": an end at the type's limit is open.
template <class T>
std::string rangeText(const Teuchos::EnhancedNumberValidator<T>& range)
{
  const bool lowOpen = !range.hasMin() || range.getMin() <= std::numeric_limits<T>::lowest();
  const bool highOpen = !range.hasMax() || range.getMax() >= std::numeric_limits<T>::max();
  return (lowOpen ? "(-inf" : "[" + boundText(range.getMin())) + ", " +
         (highOpen ? "inf)" : boundText(range.getMax()) + "]");
}

std::optional<double> parseDouble(const std::string& text)
{
  const std::string t = trimmed(text);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return std::nullopt;
  return value;
}

std::optional<int> parseInt(const std::string& text)
{
  const std::string t = trimmed(text);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(t.c_str(), &end, 10);
  if (end != t.c_str() + t.size() || errno == ERANGE || value < INT_MIN || value > INT_MAX) return std::nullopt;
  return static_cast<int>(value);
}

std::optional<bool> parseBool(const std::string& text)
{
  std::string t = trimmed(text);
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "true" || t == "yes" || t == "1") return true;
  if (t == "false" || t == "no" || t == "0") return false;
  return std::nullopt;
}

// Teuchos reads array entries with operator>>, which fails on inf and nan.
std::optional<Teuchos::Array<double>> parseArray(const std::string& text)
{
  const std::string t = trimmed(text);
  if (t.size() < 2 || t.front() != '{' || t.back() != '}') return std::nullopt;
  const std::string inside = t.substr(1, t.size() - 2);
  Teuchos::Array<double> values;
  if (trimmed(inside).empty()) return values;
  std::istringstream entries(inside);
  for (std::string entry; std::getline(entries, entry, ',');) {
    const auto value = parseDouble(entry);
    if (!value || !std::isfinite(*value)) return std::nullopt;
    values.push_back(*value);
  }
  if (inside.back() == ',') return std::nullopt;  // getline drops the empty last entry
  return values;
}

// {a, b}: each entry trimmed; an empty entry is refused.
std::optional<Teuchos::Array<std::string>> parseStringArray(const std::string& text)
{
  const std::string t = trimmed(text);
  if (t.size() < 2 || t.front() != '{' || t.back() != '}') return std::nullopt;
  const std::string inside = t.substr(1, t.size() - 2);
  Teuchos::Array<std::string> values;
  if (trimmed(inside).empty()) return values;
  std::istringstream entries(inside);
  for (std::string entry; std::getline(entries, entry, ',');) {
    if (trimmed(entry).empty()) return std::nullopt;
    values.push_back(trimmed(entry));
  }
  if (inside.back() == ',') return std::nullopt;
  return values;
}

}  // namespace

std::string trimmed(const std::string& text)
{
  const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
  const auto first = std::find_if_not(text.begin(), text.end(), blank);
  const auto last = std::find_if_not(text.rbegin(), text.rend(), blank).base();
  return first < last ? std::string(first, last) : std::string();
}

std::string numberText(double value)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string valueText(const Teuchos::any& value)
{
  if (value.type() == typeid(double)) return numberText(Teuchos::any_cast<double>(value));
  if (value.type() == typeid(int)) return std::to_string(Teuchos::any_cast<int>(value));
  if (value.type() == typeid(bool)) return Teuchos::any_cast<bool>(value) ? "true" : "false";
  if (value.type() == typeid(std::string)) return Teuchos::any_cast<std::string>(value);
  if (value.type() == typeid(Teuchos::Array<double>)) {
    std::string text = "{";
    for (const double x : Teuchos::any_cast<Teuchos::Array<double>>(value))
      text += (text.size() > 1 ? "," : "") + numberText(x);
    return text + "}";
  }
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string acceptedText(const Teuchos::ParameterEntry& validEntry)
{
  const Teuchos::ParameterEntryValidator* validator = validEntry.validator().get();
  if (validator) {
    if (const auto strings = validator->validStringValues()) {
      std::string text;
      for (const auto& s : *strings) text += (text.empty() ? "'" : ", '") + s + "'";
      return text;
    }
    if (const auto range = dynamic_cast<const Teuchos::EnhancedNumberValidator<double>*>(validator))
      return "numbers in " + rangeText(*range);
    if (const auto range = dynamic_cast<const Teuchos::EnhancedNumberValidator<int>*>(validator))
      return "integers in " + rangeText(*range);
    if (const auto point = dynamic_cast<const PointValidator*>(validator)) return point->lengthText();
  }
  if (validEntry.getAny(false).type() == typeid(bool)) return "true or false";
  return "";
}

std::optional<Teuchos::any> parseValue(const std::string& text, const std::string& typeName)
{
  if (typeName == "double") {
    if (const auto value = parseDouble(text)) return Teuchos::any(*value);
  } else if (typeName == "int") {
    if (const auto value = parseInt(text)) return Teuchos::any(*value);
  } else if (typeName == "bool") {
    if (const auto value = parseBool(text)) return Teuchos::any(*value);
  } else if (typeName == "string") {
    return Teuchos::any(trimmed(text));
  } else if (typeName == "Array(double)") {
    if (const auto value = parseArray(text)) return Teuchos::any(*value);
  } else if (typeName == "Array(string)") {
    if (const auto value = parseStringArray(text)) return Teuchos::any(*value);
  }
  return std::nullopt;
}

}  // namespace nami
