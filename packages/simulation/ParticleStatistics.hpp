#pragma once
// Global statistics of the particle set that the run log prints: neighbour
// counts within the kernel support, density relative to the reference.
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/NeighborList.hpp"

namespace nami {

struct Range {
  double min = 0.0;
  double mean = 0.0;
  double max = 0.0;
};

/// Neighbours strictly inside the kernel support (self excluded), over all ranks.
template <int Dim>
Range neighborCounts(const ParticleSet<Dim>& particles, const NeighborList<Dim>& list, double support);

/// Range of a scalar field's owned values divided by `scale`, over all ranks.
template <int Dim>
Range fieldRange(const ParticleSet<Dim>& particles, const std::string& field, double scale);

}  // namespace nami
