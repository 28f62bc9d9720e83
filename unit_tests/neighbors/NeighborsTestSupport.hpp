#pragma once
// Scenes shared by the neighbour tests: a lattice block and a random cloud
// whose positions depend only on the particle ID, so every rank count builds
// exactly the same particles.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <mpi.h>
#include <Teuchos_Comm.hpp>

#include "common/IdHash.hpp"
#include "core/ParticleSet.hpp"
#include "core/RawMpi.hpp"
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
    for (int a = 0; a < Dim; ++a) x(i, a) += jitter * dx * (2.0 * hashToUnit(particles->id(i) * 8 + a) - 1.0);
  return particles;
}

template <int Dim>
DomainSettings<Dim> unitDomain(double support, double skin, PartitionMethod method = PartitionMethod::Bisection)
{
  DomainSettings<Dim> s;
  s.lower.fill(-0.1);
  s.upper.fill(1.1);
  s.support = support;
  s.skin = skin;
  s.method = method;
  return s;
}
/// The unit block's domain with the given axes periodic ("XY" etc.): [0, 1]
/// on those, [-0.1, 1.1] on the others.
template <int Dim>
DomainSettings<Dim> periodicDomain(double support, double skin, const std::string& axes)
{
  DomainSettings<Dim> s = unitDomain<Dim>(support, skin);
  for (int a = 0; a < Dim; ++a) {
    s.periodic[a] = axes.find("XYZ"[a]) != std::string::npos;
    if (s.periodic[a]) {
      s.lower[a] = 0.0;
      s.upper[a] = 1.0;
    }
  }
  return s;
}

/// x_i - x_j on axis a, to its nearest periodic image: the brute-force
/// reference, written apart from PeriodicBox::nearestImage.
template <int Dim>
double nearestImageReference(const DomainSettings<Dim>& s, int a, double d)
{
  if (!s.periodic[a]) return d;
  const double period = s.upper[a] - s.lower[a];
  return d - period * std::round(d / period);
}

// Every particle's ID and position, on every rank.
template <int Dim>
inline void gatherAll(const ParticleSet<Dim>& particles, std::vector<GlobalId>& ids, std::vector<double>& xs)
{
  MPI_Comm comm = rawMpiComm(*particles.comm());
  const int n = particles.numOwned();
  int size = 0;
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(size), offsets(size + 1, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  ids.resize(offsets[size]);
  MPI_Allgatherv(particles.ids(), n, MPI_LONG_LONG, ids.data(), counts.data(), offsets.data(), MPI_LONG_LONG, comm);
  const ConstFieldView x = particles.field(fields::position);
  std::vector<double> mine(static_cast<std::size_t>(n) * Dim);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < Dim; ++a) mine[i * Dim + a] = x(i, a);
  for (int r = 0; r <= size; ++r) offsets[r] *= Dim;
  for (int r = 0; r < size; ++r) counts[r] *= Dim;
  xs.resize(offsets[size]);
  MPI_Allgatherv(mine.data(), n * Dim, MPI_DOUBLE, xs.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
}

}  // namespace nami::testing
