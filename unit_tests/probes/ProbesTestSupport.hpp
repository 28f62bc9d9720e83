#pragma once
// Scenes shared by the probe tests: still water on a lattice (hydrostatic
// pressure, uniform density) with a layer of wall particles under it, and a
// random cloud whose every value depends only on the particle ID.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Teuchos_Comm.hpp>

#include "common/IdHash.hpp"
#include "core/ParticleSet.hpp"
#include "scene/ParticleBuilder.hpp"

namespace nami::testing {

constexpr double waterDensity = 1000.0;
constexpr double gravity = 9.81;
// Wall particles carry a pressure no fluid reading may come near, so that any
// wall contribution to a probe shows.
constexpr double wallPressure = 1.0e9;

/// Water columns [lower, upper] of spacing dx, each with its own free surface
/// at upper[Dim-1], standing on three layers of wall particles below
/// `floor`: density 1000, pressure rho g (surface - z).
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> makeStillWater(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                                 const std::vector<std::pair<Point<Dim>, Point<Dim>>>& columns,
                                                 double dx)
{
  std::vector<LatticeBox<Dim>> boxes;
  std::vector<double> surfaces;
  for (const auto& [lower, upper] : columns) {
    boxes.emplace_back(lower, upper, dx, ParticleKind::Fluid);
    surfaces.push_back(upper[Dim - 1]);
  }
  Point<Dim> wallLower = columns.front().first, wallUpper = columns.front().second;
  for (const auto& [lower, upper] : columns)
    for (int a = 0; a < Dim; ++a) {
      wallLower[a] = std::min(wallLower[a], lower[a]);
      wallUpper[a] = std::max(wallUpper[a], upper[a]);
    }
  wallUpper[Dim - 1] = wallLower[Dim - 1];
  wallLower[Dim - 1] -= 3.0 * dx;
  boxes.emplace_back(wallLower, wallUpper, dx, ParticleKind::Wall);

  auto particles = buildParticles<Dim>(comm, boxes, waterDensity);
  particles->addField(fields::density);
  particles->addField(fields::pressure);
  const ConstFieldView x = std::as_const(*particles).field(fields::position);
  const FieldView rho = particles->field(fields::density);
  const FieldView p = particles->field(fields::pressure);
  for (int i = 0; i < particles->numOwned(); ++i) {
    // The box a particle came from, from its ID (buildParticles numbers the boxes in turn).
    GlobalId first = 0;
    std::size_t b = 0;
    while (particles->id(i) >= first + boxes[b].count()) first += boxes[b++].count();
    rho(i) = waterDensity;
    p(i) = b < surfaces.size() ? waterDensity * gravity * (surfaces[b] - x(i, Dim - 1)) : wallPressure;
  }
  return particles;
}

/// A random cloud over [0, n_a dx] per axis, jittered by up to 0.4 dx, with
/// random pressures and densities and every seventh particle a wall particle.
/// Rank r owns the IDs r, r + size, r + 2 size, ... in descending order, so
/// both the partition and the local order differ from one rank count to the
/// next.
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> makeRandomCloud(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                                  const std::array<int, Dim>& cells, double dx)
{
  GlobalId total = 1;
  for (int a = 0; a < Dim; ++a) total *= cells[a];
  std::vector<GlobalId> ids;
  for (GlobalId id = total - 1; id >= 0; --id)
    if (id % comm->getSize() == comm->getRank()) ids.push_back(id);
  auto particles = std::make_unique<ParticleSet<Dim>>(comm, ids);
  for (const auto& name : {fields::mass, fields::density, fields::pressure}) particles->addField(name);
  const FieldView x = particles->field(fields::position);
  const FieldView kind = particles->field(fields::kind);
  const FieldView m = particles->field(fields::mass);
  const FieldView rho = particles->field(fields::density);
  const FieldView p = particles->field(fields::pressure);
  for (int i = 0; i < particles->numOwned(); ++i) {
    const GlobalId id = particles->id(i);
    GlobalId rest = id;
    for (int a = 0; a < Dim; ++a) {
      const double cell = static_cast<double>(rest % cells[a]);
      rest /= cells[a];
      x(i, a) = (cell + 0.5 + 0.4 * (2.0 * hashToUnit(id * 8 + a) - 1.0)) * dx;
    }
    kind(i) = static_cast<double>(id % 7 == 0 ? ParticleKind::Wall : ParticleKind::Fluid);
    m(i) = waterDensity * std::pow(dx, Dim);
    rho(i) = waterDensity * (0.98 + 0.04 * hashToUnit(id * 8 + 5));
    p(i) = 1.0e4 * hashToUnit(id * 8 + 6);
  }
  return particles;
}

}  // namespace nami::testing
