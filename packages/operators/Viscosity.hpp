#pragma once
// Laminar viscosity in the form of Morris, Fox & Zhu (1997), eq. (10):
//   (nu lap u)_i = sum_j V_j 2 nu (r_ij . grad W_ij) / (r_ij^2 + eta^2) (u_i - u_j)
// Boundary particles have zero velocity (no slip). Built only when nu > 0.
#include <vector>

#include "core/ParticleSet.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

/// Adds dt * (nu lap u) to the velocity of owned fluid particles. Needs
/// velocity, density and mass on ghosts.
template <int Dim>
void addViscousVelocityChange(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, double nu, double eta2,
                              double dt);

}  // namespace nami
