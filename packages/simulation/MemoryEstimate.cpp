#include "simulation/MemoryEstimate.hpp"

#include <mpi.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <Teuchos_CommHelpers.hpp>

#include "core/PeakMemory.hpp"
#include "core/RawMpi.hpp"
#include "input/InputValidation.hpp"
#include "neighbors/DomainParameters.hpp"
#include "operators/PairGeometry.hpp"
#include "schemes/SchemeParameters.hpp"
#include "schemes/SchemeRegistry.hpp"

namespace nami {

namespace {
constexpr double gib = 1024.0 * 1024.0 * 1024.0;

// The bytes a particle costs above the start-up footprint:
//
//   B = P (8 F + L) [+ 12 n + 8 (k + 1) with ISPH]
//
// n: lattice points within the kernel support (25 in 2D, 93 in 3D at
// h = 1.5 dx); s: those within the search radius, support + skin (34 and
// 150 at the default skin 0.1). L: the neighbour list, 4 s + 8 bytes in
// index storage (every pair from both sides, and the row offset), c s / 8 +
// 21 in compact storage (a bit per stencil candidate, c = 2.0 candidates per
// neighbour in 2D and 3.7 in 3D, and per row its offset, sub-cell and sorted
// entry; NeighborList.hpp). F: the doubles of the particle's fields, owned
// and ghost rows together, with the Tpetra maps, imports and rebuild buffers
// they bring; P = 1.6 the peak over what is held. F = 32 in 2D (the dam break
// at 1.2e5 particles, 2 ranks, index storage: measured 638 bytes above
// start-up, model 640) and 18 in 3D, calibrated where the estimate decides
// whether a run fits: the SPHERIC deck on 2 ranks in compact storage
// measured 349 bytes at 4.9e7 particles and 363-370 at 3.0e7 (model 376),
// 392-403 at 1e6 (the rebuild's and passes' transients weigh more on a small
// run; doc/performance.md).
// A projection scheme that stores its pair geometry (Neighbors/Pair
// Geometry; 2D's default) adds one operators/PairGeometry.hpp pair (40 bytes
// in 2D, 48 in 3D) for each of the s candidates, the room it keeps.
// ISPH adds its matrix, n entries a row with value and
// column (12 bytes each, schemes/PressureMatrix.hpp), and k vectors: the
// GMRES basis of k = Num Blocks, or about 5 for CG and the other short
// recurrences.
constexpr double peakFactor = 1.6;
constexpr double fieldDoubles[2] = {32.0, 18.0};
constexpr double candidatesPerNeighbour[2] = {2.0, 3.7};

template <int Dim>
int latticePointsWithin(double radius, double dx)
{
  const int reach = static_cast<int>(std::floor(radius / dx));
  int count = 0;
  std::array<int, Dim> k;
  k.fill(-reach);
  while (true) {
    double r2 = 0.0;
    for (int a = 0; a < Dim; ++a) r2 += static_cast<double>(k[a]) * k[a] * dx * dx;
    if (r2 < radius * radius * (1.0 - 1e-9)) ++count;  // a point on the support's edge has W = 0
    int a = 0;
    while (a < Dim && ++k[a] > reach) k[a++] = -reach;
    if (a == Dim) return count;
  }
}

double availableBytes()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024.0;
  return 0.0;  // unknown: no check
}

std::string gibText(double bytes)
{
  std::ostringstream os;
  os << std::setprecision(3) << bytes / gib << " GiB";
  return os.str();
}

std::string countsText(const ParticleCounts& c)
{
  return std::to_string(c.total()) + " particles (" + std::to_string(c.fluid) + " fluid, " + std::to_string(c.wall) +
         " wall, " + std::to_string(c.dummy) + " dummy)";
}
}  // namespace

template <int Dim>
MemoryEstimate estimateMemory(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& input,
                              const SceneLayout<Dim>& scene, const Kernel<Dim>& kernel)
{
  MemoryEstimate e;
  e.particles = scene.counts();
  const int ranks = comm.getSize();
  e.ranks = ranks;
  const double imbalance = input.sublist("Partition").get<double>("Imbalance Threshold");
  e.particlesPerRank = static_cast<double>(e.particles.total()) / ranks * std::min(imbalance, double(ranks));
  e.latticeNeighbours = latticePointsWithin<Dim>(kernel.support(), scene.spacing);
  const double n = e.latticeNeighbours;
  const auto& neighbors = input.sublist("Neighbors");
  const double searched =
      latticePointsWithin<Dim>(kernel.support() * (1.0 + neighbors.get<double>("Skin")), scene.spacing);
  const bool compact = neighborStorageFromName(neighbors.get<std::string>("Storage"), Dim) == NeighborStorage::Compact;
  const double list = compact ? candidatesPerNeighbour[Dim - 2] * searched / 8.0 + 21.0 : 4.0 * searched + 8.0;
  e.bytesPerParticle = peakFactor * (8.0 * fieldDoubles[Dim - 2] + list);
  const auto& schemeList = input.sublist("Scheme");
  if (schemeName(schemeList) != "None") {
    const SchemeTraits& traits = schemeRegistry().find(schemeName(schemeList)).traits;
    if (traits.bytesPerParticle) e.bytesPerParticle += traits.bytesPerParticle(schemeList, n);
    if (traits.storesPairGeometry &&
        pairGeometryFromName(neighbors.get<std::string>("Pair Geometry"), Dim) == PairGeometryStorage::Stored)
      e.bytesPerParticle += static_cast<double>(sizeof(typename PairGeometry<Dim>::Pair)) * searched + 8.0;
  }
  const double startup = static_cast<double>(peakResidentBytes());
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, startup, Teuchos::outArg(e.startupBytes));
  return e;
}

MemoryBudget memoryBudget(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& input)
{
  MemoryBudget budget;
  const double limit = input.sublist("Run").get<double>("Memory Limit");
  if (limit > 0.0) {
    budget.bytesPerRank = limit * gib;
    budget.fromLimit = true;
    return budget;
  }
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(rawMpiComm(comm), MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int onNode = 1;
  MPI_Comm_size(node, &onNode);
  MPI_Comm_free(&node);
  const double available = availableBytes();
  // The node with the smallest share per rank decides; every rank learns it.
  struct {
    double share;
    int rank;
  } mine{available > 0.0 ? available / onNode : HUGE_VAL, comm.getRank()}, least{0.0, 0};
  MPI_Allreduce(&mine, &least, 1, MPI_DOUBLE_INT, MPI_MINLOC, rawMpiComm(comm));
  double nodeFacts[2] = {available, static_cast<double>(onNode)};
  Teuchos::broadcast(comm, least.rank, 2, nodeFacts);
  budget.bytesPerRank = least.share;
  budget.nodeAvailable = nodeFacts[0];
  budget.ranksOnNode = static_cast<int>(nodeFacts[1]);
  return budget;
}

void requireMemoryFits(const MemoryEstimate& estimate, const MemoryBudget& budget)
{
  if (!std::isfinite(budget.bytesPerRank)) return;  // MemAvailable unknown everywhere
  const double needed = budget.fromLimit ? estimate.bytesPerRank() : estimate.bytesPerRank() - estimate.startupBytes;
  if (needed <= budget.bytesPerRank) return;
  std::ostringstream os;
  os << std::setprecision(3) << "the run needs about " << gibText(needed) << " per rank ("
     << countsText(estimate.particles) << " on " << estimate.ranks << " rank(s): " << estimate.particlesPerRank
     << " per rank at " << estimate.bytesPerParticle << " bytes each"
     << (budget.fromLimit ? ", plus " + gibText(estimate.startupBytes) + " at start-up" : std::string())
     << "), more than ";
  if (budget.fromLimit)
    os << "'Nami/Run/Memory Limit' = " << budget.bytesPerRank / gib << " GiB per rank";
  else
    os << "the " << gibText(budget.bytesPerRank) << " per rank this machine has (MemAvailable "
       << gibText(budget.nodeAvailable) << " shared by " << budget.ranksOnNode << " rank(s) on the node)";
  os << "; accepted: a coarser 'Nami/Scene/Particle Spacing', more ranks or nodes, or a larger "
        "'Nami/Run/Memory Limit' (GiB per rank) when the machine has the memory (`nami DECK --dry-run` prints the "
        "estimate)";
  throw InputError(os.str());
}

void printMemoryEstimate(std::ostream& out, const MemoryEstimate& estimate, const MemoryBudget& budget)
{
  out << std::setprecision(4);
  out << "  particles: " << countsText(estimate.particles) << "\n";
  out << "  per rank: " << estimate.particlesPerRank << " particles on " << estimate.ranks
      << " rank(s) (mean share times the Imbalance Threshold), " << estimate.latticeNeighbours
      << " lattice neighbours each\n";
  out << "  memory per rank: about " << gibText(estimate.bytesPerRank()) << " (" << estimate.bytesPerParticle
      << " bytes/particle, plus " << gibText(estimate.startupBytes) << " at start-up)\n";
  if (budget.fromLimit)
    out << "  budget per rank: " << gibText(budget.bytesPerRank) << " ('Nami/Run/Memory Limit')\n";
  else if (std::isfinite(budget.bytesPerRank))
    out << "  budget per rank: " << gibText(budget.bytesPerRank) << " above start-up (MemAvailable "
        << gibText(budget.nodeAvailable) << " shared by " << budget.ranksOnNode << " rank(s) on the node)\n";
  else
    out << "  budget per rank: unknown (no MemAvailable in /proc/meminfo), not checked\n";
}

template MemoryEstimate estimateMemory<2>(const Teuchos::Comm<int>&, const Teuchos::ParameterList&,
                                          const SceneLayout<2>&, const Kernel<2>&);
template MemoryEstimate estimateMemory<3>(const Teuchos::Comm<int>&, const Teuchos::ParameterList&,
                                          const SceneLayout<3>&, const Kernel<3>&);

}  // namespace nami
