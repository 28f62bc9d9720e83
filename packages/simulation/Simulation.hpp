#pragma once
// One run of Nami, assembled from a validated input: the scene's particles,
// the kernel and the distributed domain, then the run itself.
//
//   Simulation<2> sim(comm, *input);
//   sim.run(std::cout);
#include <iosfwd>
#include <memory>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"

namespace nami {

template <int Dim>
class Simulation {
 public:
  /// Builds only what the input uses; collective.
  Simulation(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const Teuchos::ParameterList& input);
  ~Simulation();

  /// Runs and reports on `log` (rank 0 writes, the others stay silent).
  void run(std::ostream& log);

  ParticleSet<Dim>& particles() { return *particles_; }
  ParticleDomain<Dim>& domain() { return *domain_; }
  const Kernel<Dim>& kernel() const { return kernel_; }

 private:
  Teuchos::ParameterList input_;
  std::unique_ptr<ParticleSet<Dim>> particles_;
  Kernel<Dim> kernel_;
  std::unique_ptr<ParticleDomain<Dim>> domain_;
  double setupSeconds_ = 0.0;
};

}  // namespace nami
