#pragma once
// Free-surface detection by the divergence of position
// (Scheme/Free Surface Detector = Position Divergence).
//
// The SPH divergence of the position vector,
//
//   (div r)_i = s sum_j V_j (x_j - x_i) . grad_i W_ij = -s sum_j V_j r_ij^2 F_ij
//
// (F = (dW/dr)/r < 0, wall and dummy neighbours included, s the corrector's
// lattice scale 1/M, PressureGradient.hpp) with the reference volumes
// V_j = m_j / rho0, so that the criterion is geometric: m_j / rho_j would
// inflate the volumes of the low-density particles at the surface and hide
// it. It is Dim for a particle whose
// support is full and falls towards Dim/2 where half of it is empty. A fluid
// particle with (div r)_i < ratio Dim is on the free surface (E.-S. Lee et
// al. 2008 use this divergence in ISPH with 1.5 of 2 in 2D, the default
// ratio 0.75). Unlike the summation
// density, whose interior value moves by several per cent with particle
// disorder and sits a few per cent above the default density threshold
// beta = 0.95, the divergence keeps a quarter of its value between the
// interior and the threshold: disordered interior particles stay interior.
#include "core/ParticleSet.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

/// Sets fields::freeSurface on the owned rows (added if absent): 1 on the
/// fluid particles with (div r)_i < ratio Dim and rho_i < rho0, 0 on every
/// other. A compressed particle is never surface: with P = 0 at the tip of a
/// bore running along the floor, nothing would stop its compression (the
/// divergence alone let the Lobovsky front collapse to 1.5 rho0 by t = 0.27
/// s). Needs mass on ghosts and the owned rows' density. Returns the number
/// of owned particles marked.
template <int Dim>
long markFreeSurface(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, double ratio, double scale,
                     double referenceDensity);

/// (div r)_i of the header, for owned particle i.
template <int Dim>
double positionDivergence(const ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop, int i, double scale,
                          double referenceDensity);

}  // namespace nami
