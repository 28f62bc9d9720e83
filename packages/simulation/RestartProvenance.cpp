#include "simulation/RestartProvenance.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <set>
#include <sstream>
#include <vector>

#include "input/InputValidation.hpp"
#include "input/ValueText.hpp"

namespace nami {

namespace {
const char* sceneTextKey = "scene";
const char* sceneHashKey = "scene hash";

std::string fnv1a(const std::string& text)
{
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

void collectLines(const Teuchos::ParameterList& list, const std::string& path, std::vector<std::string>& lines)
{
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string where = path + "/" + list.name(it);
    const Teuchos::ParameterEntry& entry = list.entry(it);
    if (entry.isList())
      collectLines(Teuchos::getValue<Teuchos::ParameterList>(entry), where, lines);
    else
      lines.push_back(where + " = " + valueText(entry.getAny(false)));
  }
}

std::vector<std::string> linesOf(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// "'Nami/Scene/X' is A in the checkpoint, B in this deck" for each parameter whose line differs.
std::vector<std::string> sceneDifferences(const std::string& checkpoint, const std::string& deck)
{
  auto split = [](const std::vector<std::string>& lines) {
    std::map<std::string, std::string> values;
    for (const auto& line : lines) {
      const auto eq = line.find(" = ");
      values[line.substr(0, eq)] = eq == std::string::npos ? "" : line.substr(eq + 3);
    }
    return values;
  };
  const auto before = split(linesOf(checkpoint)), now = split(linesOf(deck));
  std::set<std::string> names;
  for (const auto& [name, value] : before) names.insert(name);
  for (const auto& [name, value] : now) names.insert(name);
  std::vector<std::string> differences;
  for (const auto& name : names) {
    const auto b = before.find(name), n = now.find(name);
    const std::string was = b == before.end() ? "absent" : b->second, is = n == now.end() ? "absent" : n->second;
    if (was != is) differences.push_back("'" + name + "' is " + was + " in the checkpoint, " + is + " in this deck");
  }
  return differences;
}
}  // namespace

std::string canonicalText(const Teuchos::ParameterList& list, const std::string& path)
{
  std::vector<std::string> lines;
  collectLines(list, path, lines);
  std::sort(lines.begin(), lines.end());
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

template <int Dim>
Provenance restartProvenance(const Teuchos::ParameterList& input, const Kernel<Dim>& kernel)
{
  const std::string scene = canonicalText(input.sublist("Scene"), "Nami/Scene");
  return {{"dimension", std::to_string(Dim)},
          {"particle spacing", numberText(input.sublist("Scene").get<double>("Particle Spacing"))},
          {"kernel", kernelTypeName(kernel.type())},
          {"smoothing length", numberText(kernel.smoothingLength())},
          {sceneHashKey, fnv1a(scene)},
          {sceneTextKey, scene}};
}

void requireSameProvenance(const Provenance& checkpoint, const Provenance& deck, const std::string& file)
{
  std::vector<std::string> problems;
  for (const auto& [key, value] : deck) {
    if (key == sceneTextKey) continue;  // it explains a differing hash
    const auto it = checkpoint.find(key);
    const std::string theirs = it == checkpoint.end() ? "not recorded" : it->second;
    if (theirs == value) continue;
    if (key == sceneHashKey) {
      const auto text = checkpoint.find(sceneTextKey);
      const auto differences = sceneDifferences(text == checkpoint.end() ? "" : text->second, deck.at(sceneTextKey));
      problems.push_back("the Scene sublist differs (hash " + theirs + " in the checkpoint, " + value +
                         " in this deck)" + (differences.empty() ? "" : ":"));
      for (const auto& d : differences) problems.push_back("  " + d);
    } else {
      problems.push_back("the " + key + " is " + theirs + " in the checkpoint, " + value + " in this deck");
    }
  }
  if (problems.empty()) return;
  problems.insert(problems.begin(), "--restart '" + file + "' was written by a run of another deck:");
  problems.push_back(
      "accepted: a checkpoint of this deck (same Dimension, Nami/Scene and Nami/Kernel); restart with the deck "
      "that wrote it");
  throw InputError(problems);
}

template Provenance restartProvenance<2>(const Teuchos::ParameterList&, const Kernel<2>&);
template Provenance restartProvenance<3>(const Teuchos::ParameterList&, const Kernel<3>&);

}  // namespace nami
