#include "scene/ParticleBuilder.hpp"

#include <cmath>

#include <Teuchos_Comm.hpp>

namespace nami {

template <int Dim>
std::unique_ptr<ParticleSet<Dim>> buildParticles(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                                 const std::vector<LatticeBox<Dim>>& boxes, double density)
{
  GlobalId total = 0;
  for (const auto& box : boxes) total += box.count();
  const GlobalId rank = comm->getRank(), size = comm->getSize();
  const GlobalId begin = total * rank / size, end = total * (rank + 1) / size;

  std::vector<GlobalId> ids;
  ids.reserve(end - begin);
  for (GlobalId id = begin; id < end; ++id) ids.push_back(id);
  auto particles = std::make_unique<ParticleSet<Dim>>(comm, ids);
  particles->addField(fields::mass);

  FieldView x = particles->field(fields::position);
  FieldView kind = particles->field(fields::kind);
  FieldView mass = particles->field(fields::mass);
  GlobalId first = 0;
  std::size_t b = 0;
  for (GlobalId id = begin; id < end; ++id) {
    while (id >= first + boxes[b].count()) first += boxes[b++].count();
    const int i = static_cast<int>(id - begin);
    const Point<Dim> p = boxes[b].position(id - first);
    for (int a = 0; a < Dim; ++a) x(i, a) = p[a];
    kind(i) = static_cast<double>(boxes[b].kind());
    mass(i) = density * std::pow(boxes[b].spacing(), Dim);
  }
  return particles;
}

template <int Dim>
std::unique_ptr<ParticleSet<Dim>> buildParticles(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                                 const TerrainLattice<Dim>& terrain,
                                                 const std::vector<LatticeBox<Dim>>& boxes, double density)
{
  GlobalId extra = 0;
  for (const auto& box : boxes) extra += box.count();
  const GlobalId rank = comm->getRank(), size = comm->getSize(), first = terrain.counts().total();
  const GlobalId begin = extra * rank / size, end = extra * (rank + 1) / size;
  std::vector<GlobalId> ids;
  ids.reserve(static_cast<std::size_t>(terrain.localCount() + end - begin));
  for (GlobalId k = 0; k < terrain.localCount(); ++k) ids.push_back(terrain.firstId() + k);
  for (GlobalId id = begin; id < end; ++id) ids.push_back(first + id);
  auto particles = std::make_unique<ParticleSet<Dim>>(comm, ids);
  particles->addField(fields::mass);
  FieldView x = particles->field(fields::position);
  FieldView kind = particles->field(fields::kind);
  FieldView mass = particles->field(fields::mass);
  const double m = density * std::pow(terrain.spacing(), Dim);
  int i = 0;
  const bool buildings = terrain.hasTaggedSolids();
  if (buildings) particles->addField(fields::building);
  FieldView building = buildings ? particles->field(fields::building) : FieldView();
  terrain.forEachParticle([&](const Point<Dim>& p, ParticleKind k, int b) {
    for (int a = 0; a < Dim; ++a) x(i, a) = p[a];
    kind(i) = static_cast<double>(k);
    if (buildings) building(i) = b + 1;
    mass(i++) = m;
  });
  GlobalId boxFirst = 0;
  std::size_t b = 0;
  for (GlobalId id = begin; id < end; ++id, ++i) {
    while (id >= boxFirst + boxes[b].count()) boxFirst += boxes[b++].count();
    const Point<Dim> p = boxes[b].position(id - boxFirst);
    for (int a = 0; a < Dim; ++a) x(i, a) = p[a];
    kind(i) = static_cast<double>(boxes[b].kind());
    mass(i) = density * std::pow(boxes[b].spacing(), Dim);
  }
  return particles;
}

template std::unique_ptr<ParticleSet<2>> buildParticles<2>(const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                           const std::vector<LatticeBox<2>>&, double);
template std::unique_ptr<ParticleSet<3>> buildParticles<3>(const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                           const std::vector<LatticeBox<3>>&, double);
template std::unique_ptr<ParticleSet<2>> buildParticles<2>(const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                           const TerrainLattice<2>&, const std::vector<LatticeBox<2>>&,
                                                           double);
template std::unique_ptr<ParticleSet<3>> buildParticles<3>(const Teuchos::RCP<const Teuchos::Comm<int>>&,
                                                           const TerrainLattice<3>&, const std::vector<LatticeBox<3>>&,
                                                           double);

}  // namespace nami
