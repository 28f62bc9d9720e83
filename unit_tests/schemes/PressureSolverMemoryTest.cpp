// What the pressure solvers hold, measured by a counting allocator
// (HeapCounter.hpp) rather than taken from their own accounts. On a 2D tank
// that has run three steps of the scheme, at 1, 2 and 3 ranks, a fresh set
// of PPE rows and a fresh solver prepare and solve twice on that state (the
// first solve with a new pattern). What they hold is what destroying them
// releases; what else the solves left live (MPI's free lists grow by a few
// KB when a message comes early, and keep it) is reported, not theirs.
//  - the counter sees what Kokkos and Tpetra allocate (a View and a
//    MultiVector of known size);
//  - EISPH: its rows and solver release the rows' bytes() plus the solver's
//    bytes() plus the two objects, to the allocator's slack (24 bytes a
//    block): one scratch value and the PPE arrays per row, no matrix and no
//    Krylov vectors;
//  - ISPH: the solver's bytes() is what it needs at its peak, the matrix,
//    preconditioner and Krylov vectors of the solve: no less than 99 per
//    cent of what it releases (Tpetra's bookkeeping beyond values, columns,
//    offsets, the column map's IDs and the Import's lists is a few bytes a
//    row), and within 10 per cent of the peak
//    of the solves less the rows (what the peak holds besides are the solve's
//    short-lived vectors, about five of the some 70 vectors' worth that
//    matrix, preconditioner and CG hold: 7 per cent).
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include <Kokkos_Core.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_UnitTestHarness.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "operators/PressurePoisson.hpp"
#include "schemes/EisphSolver.hpp"
#include "schemes/HeapCounter.hpp"
#include "schemes/IsphSolver.hpp"
#include "schemes/SchemesTestSupport.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace {
using namespace nami;
using namespace nami::testing;

struct Measured {
  long long held = 0;      ///< what destroying rows and solver released
  long long blocks = 0;    ///< in this many blocks
  long long peak = 0;      ///< the largest live during the solves
  long long leftover = 0;  ///< live once they are gone
  long long rowBytes = 0, solverBytes = 0, objects = 0;
  int rows = 0, ghosts = 0;
};

/// The default tank at dx = 0.01 (5000 fluid particles) after three steps
/// of `scheme`; then a fresh PressurePoisson and make() solve twice on it.
template <class Make>
Measured measure(const std::string& scheme, Make make)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  Teuchos::ParameterList input("Nami");
  input.sublist("Scheme").set("Name", scheme);
  input.sublist("Scene").set("Particle Spacing", 0.01);
  input.sublist("Time").set("Maximum Steps", 3);
  input.sublist("Output").set("Snapshot Interval", 0.0);
  input.sublist("Output").set("Directory",
                              "pressure_solver_memory_" + scheme + "_np" + std::to_string(comm->getSize()));
  validateRunInput(input);
  Simulation<2> sim(comm, input);
  std::ostringstream log;
  sim.run(log);
  auto& particles = sim.particles();
  auto& domain = sim.domain();
  const double dt = 1e-4;
  const auto solveTwice = [&](PressureSolver<2>& solver, PressurePoisson<2>& rows) {
    for (int k = 0; k < 2; ++k) {
      rows.prepare(particles, domain.neighbors(), dt, solver.usesPressureSums());
      solver.solve(particles, domain, rows, k == 0);
    }
  };
  {  // Once uncounted, so that what the maps and fields build lazily on first use exists already.
    auto solver = make(input.sublist("Scheme"));
    PressurePoisson<2> rows(testing::projectionStep(sim).settings().poisson, sim.kernel());
    solveTwice(*solver, rows);
  }
  Measured m;
  HeapCounter counter;
  auto solver = make(input.sublist("Scheme"));
  auto rows = std::make_unique<PressurePoisson<2>>(testing::projectionStep(sim).settings().poisson, sim.kernel());
  solveTwice(*solver, *rows);
  const long long live = counter.live(), blocks = counter.blocks();
  m.peak = counter.peak();
  m.rowBytes = static_cast<long long>(rows->bytes());
  m.solverBytes = static_cast<long long>(solver->bytes());
  m.objects = static_cast<long long>(sizeof(*solver) + sizeof(*rows));
  m.rows = rows->numRows();
  m.ghosts = particles.numGhosts();
  solver.reset();
  rows.reset();
  m.held = live - counter.live();
  m.blocks = blocks - counter.blocks();
  m.leftover = counter.live();
  return m;
}

void report(Teuchos::FancyOStream& out, const std::string& scheme, const Measured& m)
{
  const double n = m.rows;
  out << scheme << ", " << m.rows << " rows and " << m.ghosts << " ghosts on this rank: released " << m.held
      << " bytes in " << m.blocks << " blocks, peak " << m.peak << ", left live " << m.leftover << "; rows' bytes() "
      << m.rowBytes << ", solver's bytes() " << m.solverBytes << ", the objects " << m.objects << "; per row: rows "
      << m.rowBytes / n << ", solver held " << (m.held - m.rowBytes - m.objects) / n << ", at its peak "
      << (m.peak - m.rowBytes - m.objects) / n << ", its bytes() " << m.solverBytes / n << "\n";
}

TEUCHOS_UNIT_TEST(PressureSolverMemory, CounterSeesKokkosAndTpetra)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const std::size_t n = 100000;
  const auto map = Teuchos::rcp(new Tpetra::Map<>(n * comm->getSize(), 0, comm));  // initialises Kokkos
  long long viewBytes = 0, vectorBytes = 0, left = 0;
  {
    HeapCounter counter;
    {
      Kokkos::View<double*> view("counted", n);
      viewBytes = counter.live();
      const Tpetra::MultiVector<> vectors(map, 3);
      vectorBytes = counter.live() - viewBytes;
    }
    left = counter.live();
  }
  out << "Kokkos::View of " << n << " doubles: " << viewBytes << " bytes; Tpetra::MultiVector of 3 x " << n << ": "
      << vectorBytes << " bytes; left once gone " << left << "\n";
  // The data, and Kokkos' allocation header and record: less than 1 KiB.
  TEST_COMPARE(viewBytes, >=, static_cast<long long>(n * sizeof(double)));
  TEST_COMPARE(viewBytes, <=, static_cast<long long>(n * sizeof(double)) + 1024);
  TEST_COMPARE(vectorBytes, >=, static_cast<long long>(3 * n * sizeof(double)));
  TEST_COMPARE(vectorBytes, <=, static_cast<long long>(3 * n * sizeof(double)) + 4096);
  TEST_EQUALITY_CONST(left, 0);
}

TEUCHOS_UNIT_TEST(PressureSolverMemory, EisphHoldsItsRowsAndOneScratchValue)
{
  const Measured m = measure("EISPH", [](const Teuchos::ParameterList& scheme) {
    return std::make_unique<EisphSolver<2>>(scheme.get<int>("Sweeps"), scheme.get<bool>("Clamp Negative Pressure"));
  });
  report(out, "EISPH", m);
  const long long counted = m.rowBytes + m.solverBytes + m.objects;
  TEST_COMPARE(m.held, >=, counted);
  TEST_COMPARE(m.held, <=, counted + HeapCounter::slackPerBlock * m.blocks);
  TEST_COMPARE(m.solverBytes, >=, static_cast<long long>(m.rows * sizeof(double)));
}

TEUCHOS_UNIT_TEST(PressureSolverMemory, IsphCountsItsPeak)
{
  const Measured m = measure("ISPH", [](const Teuchos::ParameterList& scheme) {
    return std::make_unique<IsphSolver<2>>(scheme.sublist("Linear Solver"), scheme.sublist("Preconditioner"),
                                           scheme.get<bool>("Clamp Negative Pressure"));
  });
  report(out, "ISPH", m);
  const long long held = m.held - m.rowBytes - m.objects, peak = m.peak - m.rowBytes - m.objects;
  TEST_COMPARE(m.solverBytes, >=, held - held / 100);
  TEST_COMPARE(std::abs(m.solverBytes - peak), <=, peak / 10);
}

}  // namespace
