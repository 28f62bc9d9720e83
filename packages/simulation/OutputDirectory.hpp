#pragma once
// The run's output directory (Output/Directory): checked before anything is
// built, created by rank 0 once the run is ready to write, and a failure is
// every rank's, so that no rank waits in a barrier for one that gave up.
#include <string>

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

/// Throws InputError naming 'Nami/Output/Directory' when the directory could
/// not be made or written: a part of the path exists and is not a directory,
/// or the nearest existing ancestor is not writable by this process. Creates
/// nothing.
void requireOutputDirectoryUsable(const std::string& directory);

/// Collective: rank 0 creates the directory and its parents; every rank
/// throws the same InputError, naming the directory and the reason, when
/// that failed.
void createOutputDirectory(const Teuchos::Comm<int>& comm, const std::string& directory);

}  // namespace nami
