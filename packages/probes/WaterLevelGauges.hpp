#pragma once
// Water-level gauges: the free-surface height on a vertical line, as a wave
// gauge in a flume measures it. The vertical axis is the last one (y in 2D,
// z in 3D). Along the line the fluid colour function
//
//   C(z) = sum_f V_f W(|x_line(z) - x_f|),  V_f = m_f / rho_f, fluid particles only,
//
// is about 1 inside the fluid and falls to about 1/2 at a free surface. The
// level is the highest point of [bottom, top] where C >= 1/2: C is sampled
// on a step of h/4 and the crossing is refined by linear interpolation
// between the highest sample with C >= 1/2 and the sample above it. Taking
// the highest rather than the first crossing matters at the floor, where the
// fluid-only C is itself only about 1/2. A single droplet (C about
// V W(0) < 1/2 at the usual h/dx) does not count as water.
// Identical to the bit at any rank count (see ProbeContributions.hpp).
#include <array>
#include <string>
#include <vector>

#include "core/Dimension.hpp"
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

template <int Dim>
struct WaterLevelGauge {
  std::string name;
  std::array<double, Dim - 1> horizontal{};  ///< x in 2D, (x, y) in 3D
  double bottom = 0.0;                       ///< vertical range searched, bottom < top
  double top = 0.0;
};

template <int Dim>
class WaterLevelGauges {
 public:
  /// Throws std::invalid_argument on a gauge with top <= bottom.
  explicit WaterLevelGauges(std::vector<WaterLevelGauge<Dim>> gauges);

  const std::vector<WaterLevelGauge<Dim>>& gauges() const { return gauges_; }
  std::vector<std::string> names() const;

  /// One depth per gauge, in the order given: the level minus `bottom` (the
  /// water depth when bottom is the floor), 0 where the line is dry. The same
  /// on every rank. Collective over the particles' communicator; reads the
  /// owned rows of position, kind, mass and density.
  std::vector<double> measure(const ParticleSet<Dim>& particles, const Kernel<Dim>& kernel) const;

 private:
  std::vector<WaterLevelGauge<Dim>> gauges_;
};

}  // namespace nami
