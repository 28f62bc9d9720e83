#include "simulation/Simulation.hpp"

#include <chrono>
#include <iomanip>
#include <ostream>

#include <Teuchos_CommHelpers.hpp>

#include "core/KernelParameters.hpp"
#include "core/PeakMemory.hpp"
#include "input/InputValidation.hpp"
#include "neighbors/DomainParameters.hpp"
#include "operators/SummationDensity.hpp"
#include "scene/SceneParameters.hpp"
#include "simulation/ParticleStatistics.hpp"

namespace nami {

namespace {
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <int Dim>
void requireOrderedCorners(const DomainSettings<Dim>& s)
{
  for (int a = 0; a < Dim; ++a)
    if (!(s.upper[a] > s.lower[a]))
      throw InputError("Nami/Domain: 'Upper Corner' must exceed 'Lower Corner' on every axis; axis " +
                       std::to_string(a) + " has " + std::to_string(s.lower[a]) + " and " +
                       std::to_string(s.upper[a]));
}
}  // namespace

template <int Dim>
Simulation<Dim>::Simulation(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const Teuchos::ParameterList& input)
    : input_(input),
      kernel_(kernelFromParameters<Dim>(input.sublist("Kernel"), particleSpacing(input.sublist("Scene"))))
{
  const auto t0 = Clock::now();
  const auto settings = domainSettingsFromParameters<Dim>(input_, kernel_.support());
  requireOrderedCorners(settings);
  particles_ = buildScene<Dim>(comm, input_.sublist("Scene"));
  domain_ = std::make_unique<ParticleDomain<Dim>>(*particles_, settings);
  domain_->rebuild();
  setupSeconds_ = secondsSince(t0);
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;

template <int Dim>
void Simulation<Dim>::run(std::ostream& log)
{
  const auto& comm = *particles_->comm();
  const bool root = comm.getRank() == 0;
  const auto t0 = Clock::now();
  computeSummationDensity(*particles_, domain_->neighbors(), kernel_);
  const double densitySeconds = secondsSince(t0);

  const double rho0 = referenceDensity(input_.sublist("Scene"));
  const Range neighbors = neighborCounts(*particles_, domain_->neighbors(), kernel_.support());
  const Range density = fieldRange(*particles_, fields::density, rho0);
  const GlobalId n = particles_->numGlobal();
  GlobalId maxGhosts = 0, ghosts = particles_->numGhosts();
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, ghosts, Teuchos::outArg(maxGhosts));
  double rss = static_cast<double>(peakResidentBytes()), rssAll = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, rss, Teuchos::outArg(rssAll));
  const double imbalance = domain_->imbalance();
  if (!root) return;

  log << std::setprecision(6);
  log << "Nami particle block: " << Dim << "D, " << comm.getSize() << " rank(s), " << n << " particles, dx "
      << particleSpacing(input_.sublist("Scene")) << " m, " << kernelTypeName(kernel_.type()) << " h "
      << kernel_.smoothingLength() << " m\n";
  log << "  decomposition: " << input_.sublist("Partition").get<std::string>("Method") << ", imbalance "
      << imbalance << " (max/mean owned), at most " << maxGhosts << " ghosts on a rank, "
      << domain_->counters().removed << " particles removed (left the domain)\n";
  log << "  neighbours within the support: min " << neighbors.min << ", mean " << neighbors.mean << ", max "
      << neighbors.max << "\n";
  log << "  summation density / rho0: min " << density.min << ", mean " << density.mean << ", max " << density.max
      << "\n";
  log << "  time: set-up (scene + first rebuild) " << setupSeconds_ << " s, density pass " << densitySeconds
      << " s; peak memory " << rssAll / static_cast<double>(n) << " bytes/particle (all ranks' RSS)\n";
}

NAMI_INSTANTIATE_FOR_DIMENSIONS(Simulation)

}  // namespace nami
