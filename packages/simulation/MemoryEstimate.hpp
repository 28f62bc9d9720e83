#pragma once
// How much memory a run will take, from its deck alone, so that a run that
// cannot fit is refused before it builds anything (and `nami --dry-run`
// says what it would need). The particle counts are the scene's own (its
// lattice boxes, SceneLayout); the bytes per particle are a model of what
// the run allocates, calibrated on measured runs (MemoryEstimate.cpp).
#include <iosfwd>
#include <string>

#include <Teuchos_ParameterList.hpp>

#include "core/Kernel.hpp"
#include "scene/SceneLayout.hpp"

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace nami {

struct MemoryEstimate {
  ParticleCounts particles;
  int ranks = 1;
  double particlesPerRank = 0.0;  ///< the mean share times the partition's Imbalance Threshold
  int latticeNeighbours = 0;      ///< lattice points within the kernel support, the particle included
  double bytesPerParticle = 0.0;  ///< above the start-up footprint
  double startupBytes = 0.0;      ///< the largest resident memory of a rank before the scene exists
  double bytesPerRank() const { return startupBytes + particlesPerRank * bytesPerParticle; }
};

/// What the memory check compares the estimate with, per rank.
struct MemoryBudget {
  double bytesPerRank = 0.0;   ///< Run/Memory Limit, or the node's MemAvailable over its ranks
  bool fromLimit = false;      ///< Run/Memory Limit set (compared with the whole footprint)
  double nodeAvailable = 0.0;  ///< MemAvailable of the node with the smallest share per rank (bytes)
  int ranksOnNode = 1;         ///< ranks sharing that node
};

/// Collective: the estimate for a run of the validated `input` on the ranks
/// of comm, the same on every rank (the start-up footprint is the largest).
template <int Dim>
MemoryEstimate estimateMemory(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& input,
                              const SceneLayout<Dim>& scene, const Kernel<Dim>& kernel);

/// Collective: Run/Memory Limit (GiB per rank) when set, else the smallest
/// share MemAvailable / (ranks on the node) over the nodes of comm.
MemoryBudget memoryBudget(const Teuchos::Comm<int>& comm, const Teuchos::ParameterList& input);

/// Throws InputError, with the estimate and naming 'Nami/Scene/Particle
/// Spacing' and 'Nami/Run/Memory Limit', when the estimate exceeds the budget
/// (Memory Limit: the whole footprint; MemAvailable: what the run adds).
void requireMemoryFits(const MemoryEstimate& estimate, const MemoryBudget& budget);

/// The estimate and the budget, a few lines for the log.
void printMemoryEstimate(std::ostream& out, const MemoryEstimate& estimate, const MemoryBudget& budget);

}  // namespace nami
