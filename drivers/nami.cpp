// nami: runs one Nami input deck. Exit status: 0 done, 1 error (a failed
// write, named with its path), 2 bad input (the deck, the output directory,
// a run too large for the memory, a checkpoint of another deck), 3 blow-up
// (reported with step, time and worst particle). A failure on any rank ends
// the whole job, its message printed once (JobFailure).
//
// Sample runs:
//   mpirun -np 2 build/drivers/nami inputs/particle_block.xml
//   mpirun -np 2 build/drivers/nami inputs/particle_block.xml --set "Scene/Particle Spacing=0.0025"
//   build/drivers/nami --print-defaults 3 > my_run.xml
//   mpirun -np 4 build/drivers/nami inputs/dam_break_3d.xml --dry-run   # particles and memory per rank
#include <iostream>
#include <string>
#include <vector>

#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_GlobalMPISession.hpp>

#include "JobFailure.hpp"
#include "core/FreedMemory.hpp"
#include "input/DefaultsWriter.hpp"
#include "input/InputValidation.hpp"
#include "io/AbandonedFiles.hpp"
#include "simulation/BlowUpCheck.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/RunPreflight.hpp"
#include "simulation/Simulation.hpp"

namespace {
const char* usage =
    "usage: nami INPUT.xml [--set Path/To/Parameter=value ...] [--restart CHECKPOINT.h5] [--dry-run]\n"
    "       --dry-run: check the deck, print the particles and memory per rank, build and write nothing\n"
    "       nami --print-defaults [2|3]   print the complete documented input with every default\n"
    "       nami --help\n";

struct Arguments {
  std::string input;
  std::vector<std::string> overrides;
  std::string restart;
  int printDefaults = 0;  // dimension to print, 0 = run
  bool dryRun = false;
};

Arguments parse(int argc, char* argv[])
{
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") throw nami::InputError(usage);
    if (a == "--print-defaults") {
      args.printDefaults = 2;
      if (i + 1 < argc && (std::string(argv[i + 1]) == "2" || std::string(argv[i + 1]) == "3"))
        args.printDefaults = std::stoi(argv[++i]);
    } else if (a == "--set") {
      if (i + 1 >= argc) throw nami::InputError("--set needs an assignment Path/To/Parameter=value");
      args.overrides.push_back(argv[++i]);
    } else if (a == "--restart") {
      if (i + 1 >= argc) throw nami::InputError("--restart needs a checkpoint file");
      args.restart = argv[++i];
    } else if (a == "--dry-run") {
      args.dryRun = true;
    } else if (a.rfind("--set=", 0) == 0) {
      args.overrides.push_back(a.substr(6));
    } else if (a.rfind("-", 0) == 0) {
      throw nami::InputError("unknown option '" + a + "'\n" + usage);
    } else if (args.input.empty()) {
      args.input = a;
    } else {
      throw nami::InputError("more than one input file given ('" + args.input + "', '" + a + "')\n" + usage);
    }
  }
  if (args.dryRun && !args.restart.empty())
    throw nami::InputError(
        "--dry-run checks a fresh run of the deck and reads no checkpoint; accepted: --dry-run or "
        "--restart, not both");
  if (args.input.empty() && args.printDefaults == 0)
    throw nami::InputError(std::string("no input file given\n") + usage);
  return args;
}
}  // namespace

int main(int argc, char* argv[])
{
  nami::mapLargeAllocations();
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  auto comm = Teuchos::DefaultComm<int>::getComm();
  nami::JobFailure failure;
  try {
    const Arguments args = parse(argc, argv);
    if (args.printDefaults != 0) {
      if (comm->getRank() == 0) nami::writeDocumentedDefaults(std::cout, *nami::validInput(args.printDefaults));
      return 0;
    }
    const auto input = nami::loadInput(args.input, args.overrides);
    const int dim = input->get<int>("Dimension");
    if (args.dryRun) {
      if (dim == 2)
        nami::dryRun<2>(*comm, *input, std::cout);
      else
        nami::dryRun<3>(*comm, *input, std::cout);
    } else if (dim == 2) {
      nami::Simulation<2> simulation(comm, *input, args.restart);
      simulation.run(std::cout);
    } else {
      nami::Simulation<3> simulation(comm, *input, args.restart);
      simulation.run(std::cout);
    }
  } catch (const nami::InputError& e) {
    return failure.end(2, std::string("input error:\n") + e.what(), nami::abandonedHdf5Files() > 0);
  } catch (const nami::BlowUpError& e) {
    return failure.end(3, e.what(), nami::abandonedHdf5Files() > 0);
  } catch (const std::exception& e) {
    return failure.end(1, e.what(), nami::abandonedHdf5Files() > 0);
  }
  return 0;
}
