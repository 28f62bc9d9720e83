#pragma once
// Summation density, rho_i = sum_j m_j W(|x_i - x_j|, h), self included
// (seed eq. (3) with f = rho). Writes the owned rows of the "density" field.
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/NeighborList.hpp"

namespace nami {

template <int Dim>
void computeSummationDensity(ParticleSet<Dim>& particles, const NeighborList<Dim>& list, const Kernel<Dim>& kernel);

}  // namespace nami
