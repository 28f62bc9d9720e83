#pragma once
// What a run learns from its input before it builds or writes anything:
// every check that needs only the input (the domain, the scene and how it
// fits the periodic axes, the probes' placement, the output directory) and
// the memory the run will need. `nami DECK --dry-run` stops here.
#include <iosfwd>
#include <optional>

#include <Teuchos_ParameterList.hpp>

#include <vector>

#include "boundaries/MovingWall.hpp"
#include "boundaries/OpenBoundary.hpp"
#include "core/Kernel.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "operators/SpongeLayer.hpp"
#include "scene/SceneLayout.hpp"
#include "simulation/MemoryEstimate.hpp"

namespace nami {

template <int Dim>
struct Preflight {
  DomainSettings<Dim> domain;  ///< with the outflow plane of Boundaries/Outflow
  std::optional<SpongeZone> sponge;
  std::optional<MovingWallSettings<Dim>> movingWall;      ///< Boundaries/Moving Wall, its table read
  std::vector<OpenBoundarySettings<Dim>> openBoundaries;  ///< Boundaries/Inflow and Open Outlet, their series read
  SceneLayout<Dim> scene;
  /// A Block filling a box periodic on every axis: no free surface, no wall.
  bool closedBox = false;
  MemoryEstimate memory;
  MemoryBudget budget;
};

/// Collective (the memory budget); throws the same InputError on every rank.
/// The memory is estimated, not checked: requireMemoryFits(memory, budget).
template <int Dim>
Preflight<Dim> preflight(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& input,
                         const Kernel<Dim>& kernel);

/// Collective: the preflight of a validated input, its estimate printed on
/// `log` by rank 0, and the memory check. Builds and writes nothing.
template <int Dim>
void dryRun(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& input, std::ostream& log);

}  // namespace nami
