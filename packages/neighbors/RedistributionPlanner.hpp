#pragma once
// Decides, from the cell ownership, where every owned particle goes at a
// rebuild: to the rank owning its cell (migration) and, as a ghost, to every
// other rank owning one of the 3^Dim cells around it. One all-to-all exchange
// of small records; particles outside the domain box are dropped and counted,
// and so, apart, are fluid particles beyond the outflow plane.
#include <optional>
#include <vector>

#include "core/CellGrid.hpp"
#include "core/ParticleSet.hpp"
#include "core/Redistribution.hpp"
#include "neighbors/OutflowPlane.hpp"
#include "partition/CellOwnership.hpp"

namespace nami {

template <int Dim>
struct RedistributionResult {
  Redistribution plan;
  GlobalId removedLocal = 0;  ///< owned particles of this rank that left the domain (not in the plan)
  std::vector<GlobalId> removedIds;
  GlobalId deletedLocal = 0;  ///< owned fluid particles of this rank beyond the outflow plane (not in the plan)
  std::vector<GlobalId> deletedIds;
  GlobalId discardedLocal = 0;  ///< owned particles of this rank named in `discard` (not in the plan)
};

/// Collective. Owned particles end up ordered by the Z-order of their cell,
/// then by ID; ghosts are blocked by owning rank, then ordered by ID. Owned
/// particles whose IDs are in `discard` (sorted) are dropped.
template <int Dim>
RedistributionResult<Dim> planRedistribution(const ParticleSet<Dim>& particles, const CellGrid<Dim>& grid,
                                             const CellOwnership<Dim>& cellOwner,
                                             const std::optional<OutflowPlane>& outflow = std::nullopt,
                                             const std::vector<GlobalId>& discard = {});

}  // namespace nami
