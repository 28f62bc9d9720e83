#include "input/InputValidation.hpp"

#include <Teuchos_FileInputSource.hpp>
#include <Teuchos_ParameterListExceptions.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Teuchos_XMLParameterListReader.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <system_error>

#include "input/ParameterSpec.hpp"
#include "input/PointValidator.hpp"
#include "input/ValueText.hpp"

namespace nami {
namespace {

using Teuchos::ParameterEntry;
using Teuchos::ParameterList;

std::string joined(const std::vector<std::string>& lines)
{
  std::string text;
  for (const auto& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

std::string inQuotes(const std::string& text)
{
  return "'" + text + "'";
}

const ParameterList& listOf(const ParameterEntry& entry)
{
  return Teuchos::any_cast<ParameterList>(entry.getAny(false));
}

std::string typeText(const ParameterEntry& entry)
{
  return entry.isList() ? "a sublist" : entry.getAny(false).typeName();
}

// Levenshtein distance ignoring case, to suggest the name a typo was meant to be.
std::size_t editDistance(const std::string& a, const std::string& b)
{
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({above + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string unknownName(const std::string& kind, const std::string& name, const std::string& parentPath,
                        const ParameterList& valid)
{
  std::string accepted, suggestion;
  std::size_t closest = std::max<std::size_t>(2, name.size() / 3) + 1;  // farther is no longer a typo
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const std::string& candidate = valid.name(it);
    accepted += (accepted.empty() ? "" : ", ") + inQuotes(candidate);
    const std::size_t distance = editDistance(name, candidate);
    if (distance < closest) {
      closest = distance;
      suggestion = candidate;
    }
  }
  return "unknown " + kind + " " + inQuotes(parentPath + "/" + name) +
         (suggestion.empty() ? "" : " (did you mean " + inQuotes(suggestion) + "?)") + "; accepted in " +
         inQuotes(parentPath) + ": " + (accepted.empty() ? "nothing" : accepted);
}

// Users write type="int" for whole numbers; a double parameter takes them.
bool fitsDeclared(const Teuchos::any& value, const Teuchos::any& declared)
{
  return value.type() == declared.type() || (value.type() == typeid(int) && declared.type() == typeid(double));
}

Teuchos::any asDeclared(const Teuchos::any& value, const Teuchos::any& declared)
{
  if (value.type() == typeid(int) && declared.type() == typeid(double))
    return Teuchos::any(static_cast<double>(Teuchos::any_cast<int>(value)));
  return value;
}

template <class T>
bool inRange(const Teuchos::any& value, const Teuchos::EnhancedNumberValidator<T>& range)
{
  const T x = Teuchos::any_cast<T>(value);  // NaN fails both comparisons, hence is out of any range
  return (!range.hasMin() || x >= range.getMin()) && (!range.hasMax() || x <= range.getMax());
}

// What the validator of `validEntry` has against `value` (of the declared type); empty if nothing.
std::string valueProblem(const Teuchos::any& value, const ParameterEntry& validEntry, const std::string& name,
                         const std::string& parentPath)
{
  const Teuchos::ParameterEntryValidator* validator = validEntry.validator().get();
  if (!validator) return "";
  const std::string where = inQuotes(parentPath + "/" + name);
  const std::string accepted = "; accepted: " + acceptedText(validEntry);
  const auto strings = validator->validStringValues();
  if (strings && value.type() == typeid(std::string)) {
    const std::string& text = Teuchos::any_cast<std::string>(value);
    if (std::find(strings->begin(), strings->end(), text) != strings->end()) return "";
    return "bad value " + inQuotes(text) + " for " + where + accepted;
  }
  const auto realRange = dynamic_cast<const Teuchos::EnhancedNumberValidator<double>*>(validator);
  if (realRange && value.type() == typeid(double))
    return inRange(value, *realRange) ? "" : "out-of-range value " + valueText(value) + " for " + where + accepted;
  const auto intRange = dynamic_cast<const Teuchos::EnhancedNumberValidator<int>*>(validator);
  if (intRange && value.type() == typeid(int))
    return inRange(value, *intRange) ? "" : "out-of-range value " + valueText(value) + " for " + where + accepted;
  const auto point = dynamic_cast<const PointValidator*>(validator);
  if (point && value.type() == typeid(Teuchos::Array<double>)) {
    const auto length = Teuchos::any_cast<Teuchos::Array<double>>(value).size();
    if (point->acceptsLength(length)) return "";
    return "wrong length for " + where + ": given " + std::to_string(length) + " values " + valueText(value) + accepted;
  }
  // A validator declared other than through ParameterSpec speaks for itself.
  ParameterEntry entry;
  entry.setAnyValue(value);
  try {
    validator->validate(entry, name, parentPath);
    return "";
  } catch (const Teuchos::Exceptions::InvalidParameter& e) {
    return "invalid value " + inQuotes(valueText(value)) + " for " + where + ": " + e.what();
  }
}

void check(const ParameterList& input, const ParameterList& valid, const std::string& path,
           std::vector<std::string>& problems)
{
  for (auto it = input.begin(); it != input.end(); ++it) {
    const std::string& name = input.name(it);
    const ParameterEntry& given = input.entry(it);
    const ParameterEntry* expected = valid.getEntryPtr(name);
    const std::string where = path + "/" + name;
    if (!expected) {
      problems.push_back(unknownName(given.isList() ? "sublist" : "parameter", name, path, valid));
    } else if (expected->isList() != given.isList() || !fitsDeclared(given.getAny(false), expected->getAny(false))) {
      problems.push_back("wrong type for " + inQuotes(where) + ": expected " + typeText(*expected) + ", given " +
                         typeText(given) + (given.isList() ? "" : " " + inQuotes(valueText(given.getAny(false)))));
    } else if (given.isList()) {
      if (!isFreeForm(listOf(*expected))) check(listOf(given), listOf(*expected), where, problems);
    } else {
      const std::string problem =
          valueProblem(asDeclared(given.getAny(false), expected->getAny(false)), *expected, name, path);
      if (!problem.empty()) problems.push_back(problem);
    }
  }
}

// The completed input holds plain values, without the valid list's
// validators, so that it can be written and reread like any Teuchos list.
void complete(ParameterList& input, const ParameterList& valid)
{
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const std::string& name = valid.name(it);
    const ParameterEntry& expected = valid.entry(it);
    if (expected.isList()) {
      const ParameterList& validSublist = listOf(expected);
      const bool given = input.isSublist(name);
      ParameterList& sublist = input.sublist(name);
      if (!isFreeForm(validSublist))
        complete(sublist, validSublist);
      else if (!given)
        sublist.setParameters(validSublist);
      continue;
    }
    ParameterEntry* entry = input.getEntryPtr(name);
    if (entry) {
      entry->setAnyValue(asDeclared(entry->getAny(false), expected.getAny(false)));
    } else {
      ParameterEntry filled;
      filled.setAnyValue(expected.getAny(false), true);
      input.setEntry(name, filled);
    }
  }
}

// Teuchos' XML reader reads numbers leniently ("0.O1" becomes 0) and lets a
// later parameter replace an earlier one of the same name: both hide typos.
void checkXml(const Teuchos::XMLObject& list, const std::string& path, std::vector<std::string>& problems)
{
  std::set<std::string> seen;
  for (int i = 0; i < list.numChildren(); ++i) {
    const Teuchos::XMLObject& child = list.getChild(i);
    if (!child.hasAttribute("name")) continue;
    const std::string& name = child.getAttribute("name");
    const std::string where = path + "/" + name;
    if (!seen.insert(name).second) problems.push_back(inQuotes(where) + " is given more than once");
    if (child.getTag() == "ParameterList") checkXml(child, where, problems);
    if (child.getTag() != "Parameter" || !child.hasAttribute("type") || !child.hasAttribute("value")) continue;
    const std::string& type = child.getAttribute("type");
    const std::string& value = child.getAttribute("value");
    if ((type == "double" || type == "int" || type == "Array(double)") && !parseValue(value, type))
      problems.push_back("value " + inQuotes(value) + " of " + inQuotes(where) + " is not a valid " + type);
  }
}

// Teuchos' exception texts begin with source file, line and throw count; the reason is the last line.
std::string reason(const std::exception& e)
{
  std::string text = e.what();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text.substr(text.find_last_of('\n') + 1);
}

std::vector<std::string> split(const std::string& path, char separator)
{
  std::vector<std::string> names;
  std::size_t begin = 0;
  for (std::size_t end; (end = path.find(separator, begin)) != std::string::npos; begin = end + 1)
    names.push_back(path.substr(begin, end - begin));
  names.push_back(path.substr(begin));
  return names;
}

// The entry whose type an override of root/names[0]/.../names.back() takes:
// the declared one, or inside a free-form sublist its default or the value
// already given in the input.
const ParameterEntry& overrideTarget(const ParameterList& input, const ParameterList& valid,
                                     const std::vector<std::string>& names, const std::string& rootName)
{
  const ParameterList* validLevel = &valid;
  const ParameterList* inputLevel = &input;
  bool freeForm = false;
  std::string path = rootName;
  for (std::size_t k = 0;; ++k) {
    const std::string here = path + "/" + names[k];
    const ParameterEntry* validEntry = validLevel ? validLevel->getEntryPtr(names[k]) : nullptr;
    const ParameterEntry* inputEntry = inputLevel ? inputLevel->getEntryPtr(names[k]) : nullptr;
    const ParameterEntry* entry = validEntry ? validEntry : freeForm ? inputEntry : nullptr;
    if (!entry && freeForm)
      throw InputError("cannot set " + inQuotes(here) + ": it lies in a free-form sublist that neither declares " +
                       "nor is given it, so its type is unknown; give it in the input file");
    if (!entry)
      throw InputError(unknownName(k + 1 < names.size() ? "sublist" : "parameter", names[k], path, *validLevel));
    if (k + 1 == names.size()) {
      if (entry->isList()) throw InputError("cannot set " + inQuotes(here) + ": it is a sublist, not a parameter");
      return *entry;
    }
    if (!entry->isList()) throw InputError("cannot set below " + inQuotes(here) + ": it is a parameter, not a sublist");
    if (inputEntry && !inputEntry->isList())
      throw InputError("cannot set below " + inQuotes(here) + ": the input gives it as a parameter, not a sublist");
    validLevel = validEntry ? &listOf(*validEntry) : nullptr;
    inputLevel = inputEntry ? &listOf(*inputEntry) : nullptr;
    freeForm = freeForm || (validLevel && isFreeForm(*validLevel));
    path = here;
  }
}

}  // namespace

InputError::InputError(const std::string& problem) : InputError(std::vector<std::string>{problem}) {}

InputError::InputError(const std::vector<std::string>& problems)
    : std::runtime_error(joined(problems)), problems_(problems)
{
}

void validateInput(ParameterList& input, const ParameterList& valid, const std::string& rootName)
{
  std::vector<std::string> problems;
  check(input, valid, rootName, problems);
  if (!problems.empty()) throw InputError(problems);
  complete(input, valid);
}

Teuchos::RCP<ParameterList> readInputFile(const std::string& path)
{
  const std::string file = "input file " + inQuotes(path) + ": ";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(file + "is a directory; accepted: an XML file (a ParameterList named 'Nami')");
  if (std::FILE* handle = std::fopen(path.c_str(), "r"))
    std::fclose(handle);
  else
    throw InputError(file + "cannot open it: " + std::strerror(errno));
  Teuchos::XMLObject xml;
  try {
    xml = Teuchos::FileInputSource(path).getObject();
  } catch (const std::exception& e) {
    throw InputError(file + reason(e));
  }
  std::vector<std::string> problems;
  checkXml(xml, xml.hasAttribute("name") ? xml.getAttribute("name") : "", problems);
  for (auto& problem : problems) problem = file + problem;
  if (!problems.empty()) throw InputError(problems);
  // What Teuchos::getParametersFromXmlFile does, on the XML already parsed.
  try {
    Teuchos::XMLParameterListReader reader;
    reader.setAllowsDuplicateSublists(false);
    return Teuchos::rcp(new ParameterList(reader.toParameterList(xml)));
  } catch (const std::exception& e) {
    throw InputError(file + reason(e));
  }
}

void applyOverride(ParameterList& input, const ParameterList& valid, const std::string& assignment,
                   const std::string& rootName)
{
  const auto equals = assignment.find('=');
  const std::string path = trimmed(assignment.substr(0, equals));
  if (equals == std::string::npos || path.empty())
    throw InputError("malformed override " + inQuotes(assignment) +
                     "; expected <path>=<value>, e.g. 'Scene/Particle Spacing=0.01'");
  const std::vector<std::string> names = split(path, '/');
  const ParameterEntry& target = overrideTarget(input, valid, names, rootName);
  const std::string type = target.getAny(false).typeName();
  const std::string text = assignment.substr(equals + 1);
  const auto value = parseValue(text, type);
  if (!value) {
    const std::string accepted = acceptedText(target);
    throw InputError("cannot read " + inQuotes(trimmed(text)) + " as " + type + " for " +
                     inQuotes(rootName + "/" + path) + (accepted.empty() ? "" : "; accepted: " + accepted));
  }
  ParameterList* level = &input;
  for (std::size_t k = 0; k + 1 < names.size(); ++k) level = &level->sublist(names[k]);
  ParameterEntry entry;
  entry.setAnyValue(*value);
  level->setEntry(names.back(), entry);
}

}  // namespace nami
