#include "core/AgreedError.hpp"

#include <chrono>
#include <thread>
#include <vector>

#include "core/RawMpi.hpp"

namespace nami {

namespace {
constexpr std::chrono::seconds patience{5};  // how long a failed rank waits for the others
}  // namespace

std::string agreedError(MPI_Comm comm, const std::string& localError)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const bool failed = !localError.empty();
  int mine = failed ? rank : size, first = size;
  // Every rank starts the same non-blocking reduction (a blocking one would not match it).
  MPI_Request request;
  MPI_Iallreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm, &request);
  if (!failed) {
    MPI_Wait(&request, MPI_STATUS_IGNORE);  // the common case, at every probe sample: no polling delay
  } else {
    const auto deadline = std::chrono::steady_clock::now() + patience;
    int done = 0;
    while (MPI_Test(&request, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS && !done) {
      if (std::chrono::steady_clock::now() > deadline) return localError;  // the others are stuck
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  if (first == size) return "";
  int length = static_cast<int>(localError.size());
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  std::vector<char> text(localError.begin(), localError.end());
  text.resize(length);
  if (length > 0) MPI_Bcast(text.data(), length, MPI_CHAR, first, comm);
  return std::string(text.begin(), text.end());
}

std::string agreedError(const Teuchos::Comm<int>& comm, const std::string& localError)
{
  return agreedError(rawMpiComm(comm), localError);
}

}  // namespace nami
