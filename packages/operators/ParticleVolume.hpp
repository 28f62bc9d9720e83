#pragma once
// V_j = m_j / rho_j of every local particle (owned, then ghosts), the factor
// of neighbour j in the SPH sums. Formed once per operator call (one division
// per particle) so that the pair loops, which read it some 100 times per
// particle in 3D, carry no division for it; mass and density must be valid
// on ghosts.
#include "core/ParticleSet.hpp"
#include "core/ScratchArray.hpp"

namespace nami {

template <int Dim>
ScratchArray particleVolumes(const ParticleSet<Dim>& particles)
{
  const ConstFieldView mass = particles.field(fields::mass);
  const ConstFieldView rho = particles.field(fields::density);
  ScratchArray volume(static_cast<std::size_t>(particles.numLocal()));
  for (int j = 0; j < particles.numLocal(); ++j) volume[j] = mass(j) / rho(j);
  return volume;
}

}  // namespace nami
