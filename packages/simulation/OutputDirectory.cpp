#include "simulation/OutputDirectory.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <Teuchos_Comm.hpp>

#include "core/AgreedError.hpp"
#include "input/InputValidation.hpp"

namespace nami {

namespace {
std::string problem(const std::string& directory, const std::string& reason)
{
  return "parameter 'Nami/Output/Directory' = '" + directory + "': " + reason +
         "; accepted: a directory this run can create or write to";
}
}  // namespace

void requireOutputDirectoryUsable(const std::string& directory)
{
  namespace fs = std::filesystem;
  if (directory.empty()) throw InputError(problem(directory, "an empty path"));
  std::error_code ec;
  fs::path existing = fs::path(directory).lexically_normal();
  // The nearest part of the path that exists: everything below it is to be made.
  while (!existing.empty() && !fs::exists(fs::symlink_status(existing, ec))) existing = existing.parent_path();
  if (existing.empty()) existing = ".";
  if (!fs::is_directory(existing, ec))
    throw InputError(problem(directory, "'" + existing.string() + "' exists and is not a directory"));
  if (access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError(problem(directory, "cannot write in '" + existing.string() + "': " + std::strerror(errno)));
}

void createOutputDirectory(const Teuchos::Comm<int>& comm, const std::string& directory)
{
  const std::string error = rootActionError(comm, comm.getRank() == 0, [&] {
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    if (ec) throw std::runtime_error("cannot create it: " + ec.message());
  });
  if (!error.empty()) throw InputError(problem(directory, error));
}

}  // namespace nami
