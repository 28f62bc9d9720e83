#pragma once
// Creates the ParticleSet of a scene from lattice boxes. IDs run
// consecutively over the boxes in the order given; each rank creates a
// contiguous share of them, so no rank ever holds the whole scene. The first
// rebuild of the ParticleDomain then moves every particle to its owner.
#include <memory>
#include <vector>

#include <Teuchos_RCP.hpp>

#include "core/ParticleSet.hpp"
#include "scene/LatticeBox.hpp"
#include "scene/TerrainLattice.hpp"

namespace nami {

/// Fills position, kind and mass (spacing^Dim * density).
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> buildParticles(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                                 const std::vector<LatticeBox<Dim>>& boxes, double density);

/// A terrain scene: the IDs [0, terrain total) are the terrain's, each rank
/// creating its own columns' particles; the boxes (extra particles) take the
/// IDs after them, shared as above.
template <int Dim>
std::unique_ptr<ParticleSet<Dim>> buildParticles(const Teuchos::RCP<const Teuchos::Comm<int>>& comm,
                                                 const TerrainLattice<Dim>& terrain,
                                                 const std::vector<LatticeBox<Dim>>& boxes, double density);

}  // namespace nami
