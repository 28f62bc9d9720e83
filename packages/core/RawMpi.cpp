#include "core/RawMpi.hpp"

#include <stdexcept>

#include <Teuchos_DefaultMpiComm.hpp>

namespace nami {

MPI_Comm rawMpiComm(const Teuchos::Comm<int>& comm)
{
  const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(&comm);
  if (mpi == nullptr) throw std::logic_error("Nami needs an MPI communicator (Teuchos::MpiComm)");
  return *mpi->getRawMpiComm();
}

}  // namespace nami
