#pragma once
// Tsunami gauges: what a tide gauge or a numerical tsunami gauge records, on
// a bed that need not be flat. At each gauge's horizontal position:
//
//   bed     the top of the highest wall particle in the gauge's lattice
//           column (horizontal distance within dx/2 on every horizontal
//           axis, below Top): z_w + dx/2, found from the particles; Bottom
//           where the column holds none;
//   level   the water level on the vertical line from the bed to Top, as the
//           water-level gauges find it (WaterLevelGauges.hpp: the top of the
//           lowest wet stretch, C = 1/2), starting at the bed;
//   eta     level - still-water level (NaN while the gauge is dry);
//   depth   level - bed (0 while dry);
//   U       the depth-averaged horizontal velocity: the Shepard interpolant
//           u(z) = sum_f V_f W u_f / sum_f V_f W sampled on the line every h/4
//           from the bed to the level and averaged by the trapezoidal rule
//           (0 while dry).
//
// Identical to the bit at any rank count (see ProbeContributions.hpp).
#include <array>
#include <string>
#include <vector>

#include "core/Dimension.hpp"
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

template <int Dim>
struct TsunamiGauge {
  std::string name;
  std::array<double, Dim - 1> horizontal{};
  double bottom = 0.0;  ///< the bed where no wall particle stands in the column (m)
  double top = 1.0;     ///< top of the measured line (m), > bottom
};

template <int Dim>
struct TsunamiReading {
  double eta = 0.0;
  double depth = 0.0;
  double bed = 0.0;
  std::array<double, Dim - 1> velocity{};
};

template <int Dim>
class TsunamiGauges {
 public:
  /// Throws std::invalid_argument on a gauge with top <= bottom.
  TsunamiGauges(std::vector<TsunamiGauge<Dim>> gauges, double stillLevel, double dx);

  std::vector<std::string> names() const;
  /// One reading per gauge, the same on every rank. Collective; reads the
  /// owned rows of position, kind, mass, density and velocity.
  std::vector<TsunamiReading<Dim>> measure(const ParticleSet<Dim>& particles, const Kernel<Dim>& kernel) const;

 private:
  std::vector<TsunamiGauge<Dim>> gauges_;
  double stillLevel_;
  double dx_;
};

}  // namespace nami
