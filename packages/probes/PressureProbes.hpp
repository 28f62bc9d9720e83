#pragma once
// Pressure sensors on walls, as in experiments: a sensor sits on the wall at
// x_s and reads the fluid at x_p = x_s + d n, a distance d along the inward
// normal n, so that its kernel support lies in the fluid rather than across
// the wall. The reading is the Shepard-normalised interpolation over fluid
// particles only (wall and dummy particles carry mirrored or extrapolated
// pressures that are not the fluid's):
//
//   P(x_p) = sum_f V_f P_f W(|x_p - x_f|) / sum_f V_f W(|x_p - x_f|),  V_f = m_f / rho_f,
//
// and 0 where no fluid particle is within the support (a dry sensor).
// Identical to the bit at any rank count (see ProbeContributions.hpp).
#include <string>
#include <vector>

#include "core/Dimension.hpp"
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"

namespace nami {

template <int Dim>
struct PressureSensor {
  std::string name;
  Point<Dim> position{};  ///< x_s, on the wall
  Point<Dim> normal{};    ///< n, into the fluid; normalised by PressureProbes
  double offset = 0.0;    ///< d >= 0

  /// x_p = x_s + d n (with n as given).
  Point<Dim> measurementPoint() const;
};

template <int Dim>
class PressureProbes {
 public:
  /// Normalises each normal; throws std::invalid_argument on a zero normal or a negative offset.
  explicit PressureProbes(std::vector<PressureSensor<Dim>> sensors);

  const std::vector<PressureSensor<Dim>>& sensors() const { return sensors_; }
  std::vector<std::string> names() const;

  /// One pressure per sensor, in the order given, the same on every rank.
  /// Collective over the particles' communicator. Reads the owned rows of the
  /// fields position, kind, mass, density and pressure (ghosts are not needed).
  std::vector<double> measure(const ParticleSet<Dim>& particles, const Kernel<Dim>& kernel) const;

 private:
  std::vector<PressureSensor<Dim>> sensors_;
};

}  // namespace nami
