#pragma once
// Summation density, rho_i = sum_j m_j W(|x_i - x_j|, h), self included
// (seed eq. (3) with f = rho). Writes the owned rows of the "density" field;
// with DensityRows::Fluid only those of fluid particles (the schemes hold
// walls and dummies at rho0, so their sums would be thrown away: in a 3D tank
// they are about half of the rows).
#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/PairGeometry.hpp"

namespace nami {

enum class DensityRows { All, Fluid };

/// With a current `pairs` (PairGeometry.hpp) the sums read its distances
/// instead of forming them: the same terms in the same order.
template <int Dim>
void computeSummationDensity(ParticleSet<Dim>& particles, const NeighborList<Dim>& list, const Kernel<Dim>& kernel,
                             DensityRows rows = DensityRows::All, const PairGeometry<Dim>* pairs = nullptr);

}  // namespace nami
