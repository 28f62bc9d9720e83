#pragma once
// Wall contact: a fluid particle may not run into a wall.
//
// The projection keeps fluid off the walls through the wall pressure, which
// Adami's extrapolation takes from the fluid nearby (BoundaryPressure.hpp).
// A splash particle has P = 0 (it is on the free surface) and so gives the
// wall nothing to push back with: it meets the wall at the speed of the jet
// and passes through the layers; so does a jet faster than EISPH's pressure
// builds. Here, for each owned fluid particle i whose nearest boundary (wall
// or dummy) particle is closer than the contact distance d, with the wall's
// outward normal and velocity at i
//
//   n = N / |N|,  N = sum_b (x_i - x_b) W_ib,   u_w = sum_b u_b W_ib / sum_b W_ib
//
// and w = (u_i - u_w).n < 0 (approaching the wall),
//
//   u_i <- u_i - (1 + e) w n
//
// e the restitution: e = 0 removes the approach and keeps the tangential
// motion, so fluid slides along the wall as before. This is the kinematic
// no-penetration condition of a wall, applied only where the pressure has
// failed to keep the particle at its rest distance dx (the collision models
// of MPS, Koshizuka et al. 1998 and Lee et al. 2011, act on the same close
// approach, between particle pairs). The wall lattice leaves gaps of
// dx/sqrt(2) between the particles of a face in 3D (dx/2 in 2D), so d must
// exceed that for the condition to close a face. An open boundary's buffer
// particles (fields::openBoundary != 0) are not a wall: fluid must cross
// into the outlet's buffer, and is left alone near it.
#include "core/ParticleSet.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

struct WallContactSettings {
  double distance = 0.0;     ///< d (m); 0 = no contact condition
  double restitution = 0.0;  ///< e in [0, 1]
};

/// Applies the contact to the owned fluid rows' velocity (the boundary
/// particles' velocity read on ghosts). Returns the number of fluid
/// particles it changed.
template <int Dim>
long applyWallContact(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, const WallContactSettings& settings);

}  // namespace nami
