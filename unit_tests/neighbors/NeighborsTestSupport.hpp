#pragma once
// Scenes shared by the neighbour tests: a lattice block and a random cloud
// whose positions depend only on the particle ID, so every rank count builds
// exactly the same particles.
#include <cstdint>
#include <memory>
#include <vector>

#include <Teuchos_Comm.hpp>

#include "common/IdHash.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "scene/ParticleBuilder.hpp"

namespace nami::testing {

/// Unit block [0,1]^Dim on a lattice of spacing dx, each point moved by up to
/// `jitter` * dx (0 gives the exact lattice, 0.5 a random cloud).
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> makeBlock(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, double dx,
                                            double jitter)
{
  Point<Dim> lo, hi;
  lo.fill(0.0);
  hi.fill(1.0);
  auto particles = buildParticles<Dim>(comm, {LatticeBox<Dim>(lo, hi, dx, ParticleKind::Fluid)}, 1000.0);
  FieldView x = particles->field(fields::position);
  for (int i = 0; i < particles->numOwned(); ++i)
    for (int a = 0; a < Dim; ++a)
      x(i, a) += jitter * dx * (2.0 * hashToUnit(particles->id(i) * 8 + a) - 1.0);
  return particles;
}

template <int Dim>
DomainSettings<Dim> unitDomain(double support, double skin, PartitionMethod method = PartitionMethod::Metis)
{
  DomainSettings<Dim> s;
  s.lower.fill(-0.1);
  s.upper.fill(1.1);
  s.support = support;
  s.skin = skin;
  s.method = method;
  return s;
}

}  // namespace nami::testing
