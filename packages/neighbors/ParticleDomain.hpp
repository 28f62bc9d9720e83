#pragma once
// The distributed particle domain: cell ownership, migration, ghosts and the
// neighbour list, kept consistent with one call.
//
//   domain.rebuild();           // after positions moved past the skin
//   domain.updateGhosts({...}); // between rebuilds, reusing the halo Import
//
// Lists are built with radius support + skin and reused until some particle
// moved more than skin/2, so a rebuild is not needed every step.
//
// On a periodic axis a particle that crossed a face is wrapped back into the
// box at the next rebuild instead of being removed; in between it may stand
// up to skin/2 outside, which the nearest-image displacement of the pair
// loops does not notice.
#include <optional>
#include <string>
#include <vector>

#include "core/CellGrid.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/NeighborList.hpp"
#include "neighbors/OutflowPlane.hpp"
#include "partition/CellPartitioner.hpp"

namespace nami {

template <int Dim>
struct DomainSettings {
  Point<Dim> lower{};  ///< domain box; particles leaving it are removed
  Point<Dim> upper{};
  std::array<bool, Dim> periodic{};  ///< axes whose faces wrap around (period upper - lower)
  double support = 0.0;              ///< kernel support radius
  double skin = 0.0;                 ///< extra search distance (absolute length)
  NeighborStorage neighborStorage = NeighborStorage::Compact;
  PartitionMethod method = PartitionMethod::Bisection;
  /// Repartition when max/mean owned work exceeds it times the imbalance the
  /// last partition reached (when that is above 1).
  double imbalanceThreshold = 1.1;
  /// Work of a wall or dummy particle relative to a fluid one, in the partition's
  /// cell weights and in imbalance(); 1 balances particle counts.
  double boundaryWeight = 1.0;
  /// Fluid particles beyond it are deleted at the next rebuild (Boundaries/Outflow).
  std::optional<OutflowPlane> outflow;
};

struct RebuildCounters {
  int rebuilds = 0;
  int repartitions = 0;
  GlobalId removed = 0;    ///< particles that left the domain box, over all ranks
  GlobalId wrapped = 0;    ///< particles brought back across a periodic face, over all ranks
  GlobalId deleted = 0;    ///< fluid particles deleted beyond the outflow plane, over all ranks
  GlobalId discarded = 0;  ///< particles a caller asked rebuild() to drop, over all ranks
};

template <int Dim>
class ParticleDomain {
 public:
  ParticleDomain(ParticleSet<Dim>& particles, const DomainSettings<Dim>& settings);

  /// Collective: repartitions if needed, migrates, rebuilds ghosts and the
  /// list; owned particles whose IDs are in `discard` are dropped (counted
  /// as discarded).
  void rebuild(std::vector<GlobalId> discard = {});
  /// Owned particles to drop at the next rebuild, whenever it comes (the
  /// caller keeps them from acting until then); counted as discarded.
  void discardAtNextRebuild(const std::vector<GlobalId>& ids)
  {
    pending_.insert(pending_.end(), ids.begin(), ids.end());
  }
  /// Collective: true when some particle moved more than skin/2 since the
  /// last rebuild, or a fluid particle stands beyond the outflow plane.
  bool needsRebuild() const;
  void updateGhosts(const std::vector<std::string>& names) { particles_.updateGhosts(names); }

  const NeighborList<Dim>& neighbors() const { return list_; }
  const CellGrid<Dim>& grid() const { return grid_; }
  const CellOwnership<Dim>& ownership() const { return owner_; }
  const DomainSettings<Dim>& settings() const { return settings_; }
  const RebuildCounters& counters() const { return counters_; }
  /// IDs this rank removed at the last rebuild (left the domain box).
  const std::vector<GlobalId>& lastRemoved() const { return lastRemoved_; }
  /// IDs this rank deleted beyond the outflow plane at the last rebuild.
  const std::vector<GlobalId>& lastDeleted() const { return lastDeleted_; }
  /// max/mean of owned work over ranks (collective): particles weighted by kind.
  double imbalance() const;
  /// The rank that owns the cell holding p (p inside the domain box).
  int ownerOf(const Point<Dim>& p) const { return owner_.ownerOf(grid_.cellOf(p)); }

 private:
  void repartition();
  void wrapPositions();
  void migrate(const std::vector<GlobalId>& discard = {});
  double work(int i, ConstFieldView kind) const;

  ParticleSet<Dim>& particles_;
  DomainSettings<Dim> settings_;
  CellGrid<Dim> grid_;
  CellOwnership<Dim> owner_;
  NeighborList<Dim> list_;
  std::vector<double> positionsAtRebuild_;
  std::vector<GlobalId> lastRemoved_;
  std::vector<GlobalId> lastDeleted_;
  std::vector<GlobalId> pending_;  ///< discardAtNextRebuild()'s
  RebuildCounters counters_;
  double achieved_ = 1.0;  ///< imbalance() right after the last partition
};

}  // namespace nami
