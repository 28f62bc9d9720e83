#pragma once
// A sponge (damping) zone: the velocity of fluid particles in it is relaxed
// towards zero after every step,
//
//   u <- u / (1 + dt alpha(s)),  s = (x_axis - start) / (end - start),
//   alpha(s) = alpha_max s^2 for 0 <= s <= 1, 0 before the zone, alpha_max past its end,
//
// so that a wave running into it is absorbed instead of reflected: the
// damping zone of DualSPHysics (Altomare et al. 2017, Coastal Eng. 127,
// 37-54), whose velocity reduction grows smoothly from nothing at the zone's
// start, so that the start itself reflects little. The implicit form
// 1/(1 + dt alpha) (instead of 1 - dt alpha) keeps the factor in (0, 1] for
// any dt. A uniform velocity u0 held at a fixed s decays as
// u0 / (1 + dt alpha(s))^n after n steps, about exp(-alpha t).
// Start -> End gives the direction: End may lie below Start on the axis.
namespace nami {

template <int Dim>
class ParticleSet;

struct SpongeZone {
  int axis = 0;
  double start = 0.0;
  double end = 1.0;       ///< != start
  double strength = 0.0;  ///< alpha_max (1/s)

  /// alpha at a coordinate on the axis (1/s).
  double damping(double coordinate) const;
};

/// Relaxes the velocity of the owned fluid particles for a step of dt; the
/// ghosts follow at the next refresh.
template <int Dim>
void applySponge(ParticleSet<Dim>& particles, const SpongeZone& zone, double dt);

}  // namespace nami
