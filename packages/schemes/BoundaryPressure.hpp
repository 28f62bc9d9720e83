#pragma once
// Wall and dummy pressure after a solve, shared by both schemes: the
// boundary rows of PressurePoisson (Adami et al. 2012, eq. 27) evaluated with
// the new fluid pressure.
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "operators/PressurePoisson.hpp"

namespace nami {

/// Boundary rows P_b = sum_f w_bf P_f + c_b from the current fluid pressure
/// (ghosts must be fresh); refreshes the ghosts afterwards.
template <int Dim>
void applyBoundaryPressure(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain, const PressurePoisson<Dim>& rows);

}  // namespace nami
