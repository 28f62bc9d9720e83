#pragma once
// How a failed run ends, on every rank that caught an exception. When every
// rank failed together (a collective error: bad input, a failed write all
// ranks learnt of, a blow-up), rank 0 prints the message once and each rank
// returns the exit status. When some rank does not join within the grace
// period, it is waiting for this one in a collective call and would wait
// forever: this rank prints its own message and MPI_Abort ends the whole job
// with the status. A rank that cannot finalize MPI cleanly (an HDF5 file
// abandoned mid-write, io/AbandonedFiles.hpp) ends the job with MPI_Abort
// too, once the message is out.
#include <mpi.h>

#include <string>

namespace nami {

class JobFailure {
 public:
  /// Collective over MPI_COMM_WORLD: call once on every rank before the run.
  JobFailure();
  ~JobFailure();
  JobFailure(const JobFailure&) = delete;
  JobFailure& operator=(const JobFailure&) = delete;

  /// Returns the exit status when every rank failed and none must abort;
  /// otherwise aborts the job. `message` is printed as "nami: <message>"
  /// (with the rank when this rank alone failed).
  int end(int status, const std::string& message, bool mustAbort, double graceSeconds = 5.0);

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;  // a duplicate, so that nothing else can match its barrier
};

}  // namespace nami
