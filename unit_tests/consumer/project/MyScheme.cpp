// Summation density over a 2D lattice block, built only from Nami's installed
// headers and libraries. The particle at the block centre has a full kernel
// support of neighbours, so its density must match the reference density.
#include <cmath>
#include <iostream>
#include <limits>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_GlobalMPISession.hpp>

#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "operators/SummationDensity.hpp"
#include "scene/LatticeBox.hpp"
#include "scene/ParticleBuilder.hpp"

int main(int argc, char* argv[])
{
  using namespace nami;
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  auto comm = Teuchos::DefaultComm<int>::getComm();

  const double rho0 = 1000.0;
  const int cells = 41;  // odd, so one particle sits exactly at the centre (0.5, 0.5)
  const double dx = 1.0 / cells;
  const Kernel<2> kernel(KernelType::WendlandC2, 1.3 * dx);

  const Point<2> lo{0.0, 0.0}, hi{1.0, 1.0};
  auto particles = buildParticles<2>(comm, {LatticeBox<2>(lo, hi, dx, ParticleKind::Fluid)}, rho0);

  DomainSettings<2> settings;
  settings.lower = {-0.1, -0.1};
  settings.upper = {1.1, 1.1};
  settings.support = kernel.support();
  settings.skin = 0.1 * dx;
  ParticleDomain<2> domain(*particles, settings);
  domain.rebuild();
  computeSummationDensity(*particles, domain.neighbors(), kernel);

  // Owned particle nearest the centre on this rank, then the nearest overall.
  const ConstFieldView x = std::as_const(*particles).field(fields::position);
  const ConstFieldView rho = std::as_const(*particles).field(fields::density);
  double myDist = std::numeric_limits<double>::max(), myRho = -1.0;
  for (int i = 0; i < particles->numOwned(); ++i) {
    const double d = std::hypot(x(i, 0) - 0.5, x(i, 1) - 0.5);
    if (d < myDist) {
      myDist = d;
      myRho = rho(i);
    }
  }
  double dist = 0.0, centreRho = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, myDist, Teuchos::outArg(dist));
  const double candidate = myDist == dist ? myRho : -1.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, candidate, Teuchos::outArg(centreRho));

  const GlobalId total = particles->numGlobal();
  const double error = std::abs(centreRho - rho0) / rho0;
  const bool ok = total == GlobalId(cells) * cells && dist < 1e-12 && error < 0.02;
  if (comm->getRank() == 0) {
    std::cout << "NamiConsumer: ranks " << comm->getSize() << ", particles " << total
              << ", centre particle at distance " << dist << ", density " << centreRho << " (reference " << rho0
              << ", relative error " << error << ") -> " << (ok ? "PASS" : "FAIL") << std::endl;
  }
  return ok ? 0 : 1;
}
