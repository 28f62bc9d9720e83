#include "JobFailure.hpp"

#include <chrono>
#include <iostream>
#include <thread>
#include <vector>

namespace nami {

JobFailure::JobFailure()
{
  MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
}

JobFailure::~JobFailure()
{
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

int JobFailure::end(int status, const std::string& message, bool mustAbort, double graceSeconds)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm_, &rank);
  MPI_Comm_size(comm_, &size);
  MPI_Request barrier;
  MPI_Ibarrier(comm_, &barrier);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(graceSeconds);
  int everyone = 0;
  while (true) {
    MPI_Test(&barrier, &everyone, MPI_STATUS_IGNORE);
    if (everyone || std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!everyone) {
    std::cerr << "nami: rank " << rank << ": " << message
              << "\n(not every rank reached this failure: MPI_Abort ends the job)" << std::endl;
    MPI_Abort(MPI_COMM_WORLD, status);
  }
  // Every rank failed: rank 0 prints each distinct message once.
  int length = static_cast<int>(message.size());
  std::vector<int> lengths(size), offsets(size, 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm_);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    offsets[r] = total;
    total += lengths[r];
  }
  std::vector<char> text(rank == 0 ? total : 0);
  MPI_Gatherv(message.data(), length, MPI_CHAR, text.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, comm_);
  if (rank == 0) {
    std::vector<std::string> printed;
    for (int r = 0; r < size; ++r) {
      const std::string m(text.begin() + offsets[r], text.begin() + offsets[r] + lengths[r]);
      bool seen = false;
      for (const auto& p : printed) seen = seen || p == m;
      if (seen) continue;
      std::cerr << "nami: " << (r == 0 ? "" : "rank " + std::to_string(r) + ": ") << m << std::endl;
      printed.push_back(m);
    }
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, comm_);  // rank 0's status, for every rank alike
  int abort = mustAbort ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &abort, 1, MPI_INT, MPI_MAX, comm_);
  if (abort) {
    std::cerr.flush();
    MPI_Barrier(comm_);
    if (rank == 0) MPI_Abort(MPI_COMM_WORLD, status);
    MPI_Barrier(comm_);  // the abort ends this rank too
  }
  return status;
}

}  // namespace nami
