#pragma once
// Particles shared by the io tests: a lattice block whose field values are
// fixed functions of the particle ID, so a file read back on any number of
// ranks can be checked value by value; and a fresh output folder per test and
// rank count, as CTest runs the np1, np2 and np3 programs side by side.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_Comm.hpp>

#include "common/IdHash.hpp"
#include "core/ParticleSet.hpp"

namespace nami::testing {

/// Value of component c of field `salt` for particle id: full-mantissa
/// numbers, so that a lossy round trip shows.
inline double valueOf(GlobalId id, int c, int salt)
{
  return hashToUnit(id * 64 + c * 8 + salt) * 1e3 - 500.0;
}

inline bool sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// <test binary dir>/np<size>/<name>, empty; collective. The io tests share that
/// folder and ctest runs them side by side: each test needs a name of its own.
inline std::string freshDirectory(const Teuchos::Comm<int>& comm, const std::string& name)
{
  const auto dir = std::filesystem::current_path() / ("np" + std::to_string(comm.getSize())) / name;
  if (comm.getRank() == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  comm.barrier();
  return dir.string();
}

/// Point of particle id on a lattice of n^Dim points (spacing 1/n) in [0,1]^Dim.
template <int Dim>
Point<Dim> latticePoint(GlobalId id, int n)
{
  Point<Dim> x;
  for (int a = 0; a < Dim; ++a, id /= n) x[a] = (static_cast<double>(id % n) + 0.5) / n;
  return x;
}

/// n^Dim particles with "pressure" and "velocity" allocated. Rank r owns the
/// IDs r, r + size, r + 2 size, ... in descending order: nothing a reader may
/// rely on, unlike the contiguous blocks of the scene builder.
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> makeParticles(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, int n)
{
  GlobalId total = 1;
  for (int a = 0; a < Dim; ++a) total *= n;
  std::vector<GlobalId> ids;
  for (GlobalId id = total - 1; id >= 0; --id)
    if (id % comm->getSize() == comm->getRank()) ids.push_back(id);
  auto particles = std::make_unique<ParticleSet<Dim>>(comm, ids);
  particles->addField(fields::pressure);
  particles->addField(fields::velocity, Dim);
  FieldView x = particles->field(fields::position);
  for (int i = 0; i < particles->numOwned(); ++i) {
    const Point<Dim> p = latticePoint<Dim>(particles->id(i), n);
    for (int a = 0; a < Dim; ++a) x(i, a) = p[a];
  }
  return particles;
}

template <int Dim>
void setValues(ParticleSet<Dim>& particles, const std::string& name, int salt)
{
  FieldView f = particles.field(name);
  for (int i = 0; i < particles.numOwned(); ++i)
    for (int c = 0; c < f.components; ++c) f(i, c) = valueOf(particles.id(i), c, salt);
}

}  // namespace nami::testing
