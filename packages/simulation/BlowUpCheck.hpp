#pragma once
// Blow-up detection after every step: a non-finite value, a particle faster
// than a bound, or a fluid particle compressed past a density bound. The
// worst particle over all ranks is named, so the report says where it began.
#include <stdexcept>
#include <string>

#include "core/ParticleSet.hpp"

namespace nami {

struct BlowUpBounds {
  double maxSpeed = 0.0;    ///< m/s
  double maxDensity = 0.0;  ///< kg/m^3
};

struct BlowUp {
  bool found = false;
  GlobalId id = -1;
  std::string reason;  ///< e.g. "speed 41.2 m/s > 34.3"
};

/// Collective; the same answer on every rank.
template <int Dim>
BlowUp checkForBlowUp(const ParticleSet<Dim>& particles, const BlowUpBounds& bounds);

class BlowUpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nami
