// Benchmark of the particle foundation: neighbour-list rebuild, one density
// pass, ghost exchange, memory. Prints numbers; asserts nothing.
//
// Sample runs:
//   mpirun -np 1 build/drivers/nami-bench-neighbors --dim 2 --particles 1e6
//   mpirun -np 2 build/drivers/nami-bench-neighbors --dim 3 --particles 1e6 --repeat 5 --storage Indices
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_GlobalMPISession.hpp>
#include <Teuchos_TimeMonitor.hpp>

#include "core/Kernel.hpp"
#include "core/PeakMemory.hpp"
#include "neighbors/DomainParameters.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "operators/SummationDensity.hpp"
#include "scene/ParticleBuilder.hpp"

namespace {
using namespace nami;
using Clock = std::chrono::steady_clock;

struct Options {
  int dim = 3;
  double particles = 1e6;
  int repeat = 3;
  double hOverDx = 1.3;
  std::string kernel = "Wendland C2";
  std::string partition = "METIS";
  std::string storage = "Automatic";  // as Neighbors/Storage
};

double seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

// Slowest rank's time, the one that sets the pace.
double slowest(const Teuchos::Comm<int>& comm, double t)
{
  double worst = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, t, Teuchos::outArg(worst));
  return worst;
}

template <int Dim>
void run(const Options& opt)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  const double side = 1.0;
  const double dx = side / std::round(std::pow(opt.particles, 1.0 / Dim));
  const Kernel<Dim> kernel(kernelTypeFromName(opt.kernel), opt.hOverDx * dx);
  Point<Dim> lo, hi;
  lo.fill(0.0);
  hi.fill(side);
  const std::size_t rssBefore = peakResidentBytes();
  auto particles = buildParticles<Dim>(comm, {LatticeBox<Dim>(lo, hi, dx, ParticleKind::Fluid)}, 1000.0);
  DomainSettings<Dim> settings;
  settings.lower.fill(-0.05);
  settings.upper.fill(side + 0.05);
  settings.support = kernel.support();
  settings.skin = 0.1 * kernel.support();
  settings.method = partitionMethodFromName(opt.partition);
  settings.neighborStorage = neighborStorageFromName(opt.storage, Dim);
  ParticleDomain<Dim> domain(*particles, settings);
  domain.rebuild();  // first distribution, not timed
  computeSummationDensity(*particles, domain.neighbors(), kernel);

  double rebuild = 1e300, density = 1e300, ghosts = 1e300;
  for (int r = 0; r < opt.repeat; ++r) {
    comm->barrier();
    auto t0 = Clock::now();
    domain.rebuild();
    auto t1 = Clock::now();
    computeSummationDensity(*particles, domain.neighbors(), kernel);
    auto t2 = Clock::now();
    domain.updateGhosts({fields::position, fields::density});
    auto t3 = Clock::now();
    rebuild = std::min(rebuild, slowest(*comm, seconds(t0, t1)));
    density = std::min(density, slowest(*comm, seconds(t1, t2)));
    ghosts = std::min(ghosts, slowest(*comm, seconds(t2, t3)));
  }

  double pairs = static_cast<double>(domain.neighbors().numPairs()), pairsAll = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, pairs, Teuchos::outArg(pairsAll));
  double structures = static_cast<double>(particles->bytes() + domain.neighbors().bytes()), structuresAll = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, structures, Teuchos::outArg(structuresAll));
  double list = static_cast<double>(domain.neighbors().bytes()), listAll = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, list, Teuchos::outArg(listAll));
  double rss = static_cast<double>(peakResidentBytes() - rssBefore), rssAll = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, rss, Teuchos::outArg(rssAll));
  const double n = static_cast<double>(particles->numGlobal());
  const double imbalance = domain.imbalance();  // collective
  if (comm->getRank() == 0) {
    std::printf("dim %d  ranks %d  particles %.0f  kernel %s h/dx %.2f  partition %s  neighbour storage %s\n", Dim,
                comm->getSize(), n, opt.kernel.c_str(), opt.hOverDx, opt.partition.c_str(),
                settings.neighborStorage == NeighborStorage::Compact ? "Compact" : "Indices");
    std::printf("neighbours/particle %.1f  imbalance %.3f\n", pairsAll / n, imbalance);
    std::printf("rebuild (migration+ghosts+list) %.4f s\n", rebuild);
    std::printf("density pass %.4f s  = %.3g pairs/s  = %.3g pairs/s/rank\n", density, pairsAll / density,
                pairsAll / density / comm->getSize());
    std::printf("ghost exchange (position+density) %.4f s\n", ghosts);
    std::printf("rebuild / density pass %.2f\n", rebuild / density);
    std::printf("bytes/particle: fields+ids+list %.0f (the list %.0f)  peak RSS growth %.0f\n", structuresAll / n,
                listAll / n, rssAll / n);
  }
  Teuchos::TimeMonitor::summarize(std::cout, false, true, false);
}
}  // namespace

int main(int argc, char* argv[])
{
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  Options opt;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--dim")
      opt.dim = std::atoi(value.c_str());
    else if (key == "--particles")
      opt.particles = std::atof(value.c_str());
    else if (key == "--repeat")
      opt.repeat = std::atoi(value.c_str());
    else if (key == "--h-over-dx")
      opt.hOverDx = std::atof(value.c_str());
    else if (key == "--kernel")
      opt.kernel = value;
    else if (key == "--partition")
      opt.partition = value;
    else if (key == "--storage") {
      if (value != "Automatic" && value != "Compact" && value != "Indices") {
        std::fprintf(stderr, "--storage %s: accepted: Automatic, Compact, Indices\n", value.c_str());
        return 2;
      }
      opt.storage = value;
    } else {
      std::fprintf(stderr,
                   "unknown option %s; accepted: --dim --particles --repeat --h-over-dx --kernel --partition "
                   "--storage (Automatic, Compact, Indices)\n",
                   key.c_str());
      return 2;
    }
  }
  if (opt.dim == 2)
    run<2>(opt);
  else if (opt.dim == 3)
    run<3>(opt);
  else {
    std::fprintf(stderr, "--dim must be 2 or 3\n");
    return 2;
  }
  return 0;
}
