#pragma once
// One rank's failure made every rank's: a rank that throws while the others
// go on to the next collective call leaves them waiting forever. Where only
// some ranks can fail (rank 0 writing a file, one rank's share of a write),
// each rank passes what it found, and all learn the same message.
//
// A rank that failed waits for the others a few seconds only: a library may
// have left out, on that rank, a collective call the others now wait in
// (parallel HDF5 does so after a failed metadata write). It then keeps its
// own message; its exception reaches the driver, which ends the job with
// MPI_Abort when the other ranks do not fail with it (drivers/JobFailure).
#include <mpi.h>

#include <exception>
#include <string>

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

/// Collective. `localError` is this rank's failure (empty: none). Returns, on
/// every rank, the message of the lowest rank that failed, or an empty string.
std::string agreedError(MPI_Comm comm, const std::string& localError);
std::string agreedError(const Teuchos::Comm<int>& comm, const std::string& localError);

/// Collective. Runs `action` on rank 0 only; returns on every rank the
/// what() of the std::exception it threw, or an empty string.
template <class Action>
std::string rootActionError(const Teuchos::Comm<int>& comm, bool root, Action action)
{
  std::string error;
  if (root) {
    try {
      action();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  return agreedError(comm, error);
}

}  // namespace nami
