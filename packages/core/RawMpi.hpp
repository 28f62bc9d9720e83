#pragma once
// The MPI communicator behind a Teuchos::Comm, for the few exchanges that are
// plainer in MPI than through Teuchos (all-to-all of variable-size records).
#include <mpi.h>

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

MPI_Comm rawMpiComm(const Teuchos::Comm<int>& comm);

}  // namespace nami
