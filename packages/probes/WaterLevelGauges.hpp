#pragma once
// Water-level gauges: the free-surface height on a vertical line, as a wave
// gauge in a flume measures it. The vertical axis is the last one (y in 2D,
// z in 3D). Along the line the fluid colour function
//
//   C(z) = sum_f V_f W(|x_line(z) - x_f|),  V_f = m_f / rho_f, fluid particles only,
//
// is about 1 inside the fluid and falls to about 1/2 at a free surface. The
// level is the top of the lowest wet stretch of [bottom, top]: C is sampled
// upward on a step of h/4 from bottom, dry samples under the water are
// skipped (at the floor the fluid-only C is itself only about 1/2), and the
// level is where C first falls through 1/2 above the first sample with
// C >= 1/2, refined by linear interpolation between that wet sample and the
// dry one above it. Splash above the water column, separated from it by air,
// is not water level: a droplet or sheet falling through the line does not
// lift the reading, as it does not wet a wave gauge's wire to the floor.
// A single droplet on a dry line (C about V W(0) < 1/2 at the usual h/dx)
// does not count either; a sheet of splash over a dry line does, read from
// the gauge's bottom.
// Identical to the bit at any rank count (see ProbeContributions.hpp).
#include <array>
#include <string>
#include <vector>

#include "core/Dimension.hpp"
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

class ProbeContributions;

/// The level on the vertical line at `horizontal` between bottom and top,
/// found as above from the fluid records [begin, end) of `records` (each
/// starting x_f (Dim), V_f), or NaN when the line is dry.
template <int Dim>
double waterLevelOnLine(const ProbeContributions& records, int begin, int end,
                        const std::array<double, Dim - 1>& horizontal, double bottom, double top,
                        const Kernel<Dim>& kernel);

/// The fluid colour function C at (horizontal, z) from the same records, summed in their order.
template <int Dim>
double colourOnLine(const ProbeContributions& records, int begin, int end,
                    const std::array<double, Dim - 1>& horizontal, double z, const Kernel<Dim>& kernel);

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
