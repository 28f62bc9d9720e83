// Main of every unit-test program: Teuchos' harness, MPI-aware. A test fails
// on any rank -> the program fails on all ranks.
#include <Teuchos_GlobalMPISession.hpp>
#include <Teuchos_UnitTestRepository.hpp>

int main(int argc, char* argv[])
{
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  return Teuchos::UnitTestRepository::runUnitTestsFromMain(argc, argv);
}
