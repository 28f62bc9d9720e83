#pragma once
// Corrector of the projection, seed eqs. (6)-(7), with the symmetric,
// momentum-conserving SPH gradient:
//   (grad P / rho)_i = sum_j m_j (P_i / rho_i^2 + P_j / rho_j^2) grad_i W_ij
#include "core/ParticleSet.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

/// u_i -= dt scale (grad P / rho)_i for owned fluid particles. Needs
/// pressure, density and mass on ghosts. `scale` = 1 / latticeGradientMoment
/// makes the gradient exact for a linear field on the initial lattice (the
/// hydrostatic state), as the mass scaling makes the density exact there.
template <int Dim>
void applyPressureCorrection(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, double dt, double scale);

}  // namespace nami
