#pragma once
// Lattice blocks for the operator tests, built through the real scene code
// (a Block scene, Scheme/Name = None) at any rank count, and the lattice sum
// that says what an SPH Laplacian returns on them.
//
// On the unit lattice block every particle has m = rho0 dx^Dim / S_W, with
// S_W = sum_k dx^Dim W(|x_k|) over the infinite lattice (core/Kernel.hpp,
// latticeSum), so that the summation density of a particle whose support
// lies inside the block is rho0 to rounding. For such a particle i, a field
// f = c + g.x + x.Q x / 2 has f_i - f_j = grad f_i . r_ij - r_ij.Q r_ij / 2
// (r_ij = x_i - x_j), and a coefficient c(|r_ij|) summed over the lattice
// neighbours cancels every odd power of r_ij and every r_a r_b with a != b
// (the lattice is symmetric under reflections and permutations of the
// axes), leaving
//   sum_j (m_j / rho0) 2 F_ij r_ij^2/(r_ij^2 + eta^2) (f_i - f_j) = Lambda(eta^2) tr Q
//   Lambda(eta^2) = sum_k dx^Dim (-x_k,0^2) F(|x_k|) |x_k|^2/(|x_k|^2 + eta^2) / S_W
// with F = (dW/dr)/r. Lambda(0) is latticeGradientMoment, M (0.992 for
// Wendland C2 at h = 1.5 dx in 2D), what the SPH gradient returns for f =
// x_0; tr Q is the exact Laplacian. Every lattice neighbour has |x_k| >= dx
// and -F >= 0, so M / (1 + eta^2/dx^2) <= Lambda(eta^2) <= M: the bound on
// how far from the exact Laplacian the lattice puts the Morris / Cummins-
// Rudman Laplacian (3 per cent at eta^2 = 0.01 h^2, h = 1.5 dx).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>

#include "core/Kernel.hpp"
#include "operators/SummationDensity.hpp"
#include "simulation/InputSchema.hpp"
#include "simulation/Simulation.hpp"

namespace nami::testing {

using CommPtr = Teuchos::RCP<const Teuchos::Comm<int>>;

/// A Block scene (no scheme) of spacing dx filling the unit box (up to
/// `height` on the last axis), with free surfaces all round (the domain a
/// little larger) or periodic on every axis, the lattice perturbed by
/// `amplitude` dx (Scene/Perturbation); velocity, pressure and density
/// fields added (zero), and the summation density formed on owned rows and
/// ghosts.
template <int Dim>
std::unique_ptr<Simulation<Dim>> makeLatticeBlock(const CommPtr& comm, double dx, double rho0, bool periodic = false,
                                                  double amplitude = 0.0, double height = 1.0)
{
  Teuchos::ParameterList input("Nami");
  input.set("Dimension", Dim);
  input.sublist("Scheme").set("Name", std::string("None"));
  auto& scene = input.sublist("Scene");
  scene.set("Type", std::string("Block"));
  scene.set("Particle Spacing", dx);
  scene.set("Reference Density", rho0);
  scene.sublist("Block").set("Lower Corner", Teuchos::Array<double>(Dim, 0.0));
  Teuchos::Array<double> upper(Dim, 1.0);
  upper[Dim - 1] = height;
  scene.sublist("Block").set("Upper Corner", upper);
  scene.sublist("Perturbation").set("Amplitude", amplitude);
  auto& domain = input.sublist("Domain");
  domain.set("Lower Corner", Teuchos::Array<double>(Dim, periodic ? 0.0 : -0.2));
  domain.set("Upper Corner", Teuchos::Array<double>(Dim, periodic ? 1.0 : 1.2));
  domain.set("Periodic Axes", periodic ? std::string(Dim == 2 ? "XY" : "XYZ") : std::string("None"));
  validateRunInput(input);
  auto sim = std::make_unique<Simulation<Dim>>(comm, input);
  auto& particles = sim->particles();
  particles.addField(fields::velocity, Dim);
  particles.addField(fields::pressure);
  particles.addField(fields::density);
  computeSummationDensity(particles, sim->domain().neighbors(), sim->kernel());
  sim->domain().updateGhosts({fields::density});
  return sim;
}

/// Distance of local particle i from the nearest face of the unit box.
template <int Dim>
double depthInUnitBox(const ParticleSet<Dim>& particles, int i)
{
  const ConstFieldView x = particles.field(fields::position);
  double depth = 1.0;
  for (int a = 0; a < Dim; ++a) depth = std::min({depth, x(i, a), 1.0 - x(i, a)});
  return depth;
}

/// Lambda(eta^2) of the header comment, summed here over the lattice apart
/// from the code's own lattice sums.
template <int Dim>
double latticeLaplacianFactor(const Kernel<Dim>& kernel, double dx, double eta2)
{
  const int m = static_cast<int>(std::ceil(kernel.support() / dx));
  const int mz = Dim == 3 ? m : 0;
  double laplacian = 0.0, unity = 0.0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -mz; k <= mz; ++k) {
        const double x0 = i * dx, r2 = dx * dx * (i * i + j * j + k * k), r = std::sqrt(r2);
        unity += kernel.value(r);
        if (r2 > 0.0) laplacian += -x0 * x0 * kernel.gradientFactor(r) * r2 / (r2 + eta2);
      }
  return laplacian / unity;  // the dx^Dim of both sums cancel
}

inline double globalMax(const Teuchos::Comm<int>& comm, double v)
{
  double g = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, v, Teuchos::outArg(g));
  return g;
}

inline int globalSum(const Teuchos::Comm<int>& comm, int v)
{
  int g = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, v, Teuchos::outArg(g));
  return g;
}

}  // namespace nami::testing
