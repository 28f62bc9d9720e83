#include "schemes/SchemeRegistry.hpp"

#include <dlfcn.h>

#include <set>
#include <stdexcept>

#include "input/InputValidation.hpp"

namespace nami {

namespace {
// The library being loaded, for the origin of the registrations it makes.
std::string& loadingLibrary()
{
  static std::string path;
  return path;
}

std::vector<std::string>& registrationErrors()
{
  static std::vector<std::string> errors;
  return errors;
}
}  // namespace

void SchemeRegistry::add(SchemeEntry entry)
{
  if (entry.name.empty() || entry.name == "None")
    throw std::invalid_argument("a scheme cannot be registered as '" + entry.name +
                                "' (empty, or None, which means no time stepping)");
  if (!entry.make2 || !entry.make3)
    throw std::invalid_argument("scheme '" + entry.name + "' (" + entry.origin +
                                ") registered without a factory for both 2D and 3D");
  const auto found = entries_.find(entry.name);
  if (found != entries_.end())
    throw std::invalid_argument("scheme '" + entry.name + "' registered twice: " + found->second.origin + " and " +
                                entry.origin);
  const std::string name = entry.name;
  entries_.emplace(name, std::move(entry));
}

const SchemeEntry& SchemeRegistry::find(const std::string& name) const
{
  const auto found = entries_.find(name);
  if (found != entries_.end()) return found->second;
  std::string accepted;
  for (const auto& n : names()) accepted += (accepted.empty() ? "" : ", ") + n;
  throw InputError("parameter 'Nami/Scheme/Name' = '" + name + "' is not a registered scheme; accepted: " + accepted +
                   " (and None; a scheme from outside Nami is loaded with Run/Scheme Libraries)");
}

std::vector<std::string> SchemeRegistry::names() const
{
  std::vector<std::string> out;
  for (const auto& [name, entry] : entries_) out.push_back(name);
  return out;
}

SchemeRegistry& schemeRegistry()
{
  static SchemeRegistry registry;
  return registry;
}

SchemeRegistration::SchemeRegistration(SchemeEntry entry)
{
  entry.origin = loadingLibrary().empty() ? "built in" : "by " + loadingLibrary();
  try {
    schemeRegistry().add(std::move(entry));
  } catch (const std::exception& e) {
    registrationErrors().push_back(e.what());
  }
}

void checkSchemeRegistrations()
{
  if (!registrationErrors().empty()) throw InputError(registrationErrors());
}

void loadSchemeLibrary(const std::string& path, const std::string& parameter)
{
  static std::set<std::string> loaded;
  if (loaded.count(path)) return;
  loadingLibrary() = path;
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  loadingLibrary().clear();
  if (!handle)
    throw InputError("parameter '" + parameter + "': cannot load '" + path + "': " + dlerror() +
                     "; accepted: the path of a shared library that registers schemes (SchemeRegistry.hpp)");
  loaded.insert(path);
  try {
    checkSchemeRegistrations();
  } catch (const InputError& e) {
    throw InputError("parameter '" + parameter + "': library '" + path + "': " + e.what());
  }
}

}  // namespace nami
