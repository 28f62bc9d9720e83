// Benchmark of the probes' sampling cost against the number of probes: a 3D
// basin of still water over a wall bed three layers deep, with G tsunami
// gauges, G water-level gauges, G pressure sensors and G run-up transects on
// a regular grid over it. Times one measure() of each kind (the slowest
// rank's, best of --repeat). Prints numbers; asserts nothing.
//
//   mpirun -np 2 build/drivers/nami-bench-probes --particles 1e6 --probes 100
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_GlobalMPISession.hpp>

#include "core/Kernel.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "probes/PressureProbes.hpp"
#include "probes/RunUp.hpp"
#include "probes/TsunamiGauges.hpp"
#include "probes/WaterLevelGauges.hpp"
#include "scene/ParticleBuilder.hpp"

namespace {
using namespace nami;
using Clock = std::chrono::steady_clock;

template <class F>
double bestOf(const Teuchos::Comm<int>& comm, int repeat, F&& f)
{
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    comm.barrier();
    const auto t0 = Clock::now();
    f();
    double t = std::chrono::duration<double>(Clock::now() - t0).count(), worst = 0.0;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, t, Teuchos::outArg(worst));
    best = std::min(best, worst);
  }
  return best;
}

int run(double target, int probes, int repeat)
{
  auto comm = Teuchos::DefaultComm<int>::getComm();
  // A basin 4 x 4 x 0.1 (fluid) over a bed three layers deep: dx from the particle target.
  const double side = 4.0, depth = 0.1;
  const double dx = std::cbrt(side * side * (depth + 0.03) / target);
  const Kernel<3> kernel(KernelType::WendlandC2, 1.3 * dx);
  const std::vector<LatticeBox<3>> boxes{
      LatticeBox<3>({0.0, 0.0, 0.0}, {side, side, depth}, dx, ParticleKind::Fluid),
      LatticeBox<3>({0.0, 0.0, -3.0 * dx}, {side, side, 0.0}, dx, ParticleKind::Wall)};
  auto particles = buildParticles<3>(comm, boxes, 1000.0);
  particles->addField(fields::density);
  particles->addField(fields::pressure);
  particles->addField(fields::velocity, 3);
  {
    const FieldView rho = particles->field(fields::density);
    for (int i = 0; i < particles->numOwned(); ++i) rho(i) = 1000.0;
  }
  DomainSettings<3> settings;
  settings.lower = {-0.1, -0.1, -0.2};
  settings.upper = {side + 0.1, side + 0.1, 0.3};
  settings.support = std::max(kernel.support(), 2.5 * dx);
  settings.skin = 0.1 * settings.support;
  ParticleDomain<3> domain(*particles, settings);
  domain.rebuild();

  const int perSide = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(probes)))));
  const int count = perSide * perSide;
  std::vector<TsunamiGauge<3>> tsunami;
  std::vector<WaterLevelGauge<3>> levels;
  std::vector<PressureSensor<3>> sensors;
  std::vector<RunUpTransect<3>> transects;
  for (int i = 0; i < perSide; ++i)
    for (int j = 0; j < perSide; ++j) {
      const double gx = side * (i + 0.5) / perSide, gy = side * (j + 0.5) / perSide;
      const std::string name = "g" + std::to_string(i * perSide + j);
      tsunami.push_back(TsunamiGauge<3>{name, {gx, gy}, -0.2, 0.3});
      levels.push_back(WaterLevelGauge<3>{name, {gx, gy}, 0.0, 0.3});
      sensors.push_back(PressureSensor<3>{name, {gx, gy, 0.5 * depth}, {0.0, 0.0, 1.0}, 0.0});
      transects.push_back(RunUpTransect<3>{name, {gx - 0.1, gy}, {gx + 0.1, gy}, dx});
    }
  const TsunamiGauges<3> tsunamiGauges(tsunami, depth, dx);
  const WaterLevelGauges<3> levelGauges(levels);
  const PressureProbes<3> pressureProbes(sensors);
  const RunUp<3> runUp(transects, dx);

  const double tTsunami = bestOf(*comm, repeat, [&] { tsunamiGauges.measure(*particles, kernel); });
  const double tLevel = bestOf(*comm, repeat, [&] { levelGauges.measure(*particles, kernel); });
  const double tPressure = bestOf(*comm, repeat, [&] { pressureProbes.measure(*particles, kernel); });
  const double tRunUp = bestOf(*comm, repeat, [&] { runUp.measure(*particles, domain.neighbors()); });
  const double n = static_cast<double>(particles->numGlobal());
  if (comm->getRank() == 0) {
    std::printf("ranks %d  particles %.0f  dx %.4g m  probes of each kind %d\n", comm->getSize(), n, dx, count);
    std::printf(
        "seconds per measure: tsunami gauges %.4g  water-level gauges %.4g  pressure sensors %.4g  "
        "run-up transects %.4g\n",
        tTsunami, tLevel, tPressure, tRunUp);
    std::printf("nanoseconds per particle: %.3g  %.3g  %.3g  %.3g\n", 1e9 * tTsunami / n, 1e9 * tLevel / n,
                1e9 * tPressure / n, 1e9 * tRunUp / n);
  }
  return 0;
}
}  // namespace

int main(int argc, char* argv[])
{
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  double particles = 1e6;
  int probes = 100, repeat = 3;
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", key.c_str());
      return 2;
    }
    if (key == "--particles")
      particles = std::atof(argv[i + 1]);
    else if (key == "--probes")
      probes = std::atoi(argv[i + 1]);
    else if (key == "--repeat")
      repeat = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s; accepted: --particles --probes --repeat\n", key.c_str());
      return 2;
    }
  }
  if (!(particles >= 1e3) || probes < 1 || repeat < 1) {
    std::fprintf(stderr, "needs --particles >= 1e3, --probes >= 1, --repeat >= 1\n");
    return 2;
  }
  return run(particles, probes, repeat);
}
