#pragma once
// Sub-particle-scale (SPS) eddy viscosity of Smagorinsky type, the LES closure
// of incompressible SPH (Gotoh, Shibahara & Sakai 2001; Lo & Shao 2002;
// Shao & Gotoh 2005):
//
//   nu_t,i = (C_s dx)^2 |S_i|,   |S| = sqrt(2 S:S),   S = (grad u + grad u^T) / 2,
//   (grad u)_i = g sum_j V_j (u_j - u_i) (x) grad_i W_ij,
//
// g the lattice gradient normalisation (1 / latticeGradientMoment), so that
// a linear field's gradient is exact on the lattice. Boundary particles take
// part with their (zero) velocity, which gives the wall shear. nu_t vanishes
// as dx -> 0, so it does not change what the scheme converges to.
#include <cmath>
#include <string>

#include "core/ParticleSet.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

namespace fields {
inline const std::string eddyViscosity = "eddy viscosity";
}

/// The model's constants: nu_t = (coefficient spacing)^2 |S|, with the SPH
/// velocity gradient scaled by gradientScale.
struct SmagorinskyModel {
  double coefficient = 0.12;   ///< C_s
  double spacing = 0.0;        ///< dx, the filter width
  double gradientScale = 1.0;  ///< 1 / latticeGradientMoment
};

/// nu_t of one particle from its unscaled SPH gradient grad[a][b] = sum_j V_j (u_j - u_i)_a (r_ij)_b F_ij.
template <int Dim>
double smagorinskyViscosity(const double (&grad)[Dim][Dim], const SmagorinskyModel& model)
{
  double ss = 0.0;  // S:S
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) {
      const double s = 0.5 * model.gradientScale * (grad[a][b] + grad[b][a]);
      ss += s * s;
    }
  const double length = model.coefficient * model.spacing;
  return length * length * std::sqrt(2.0 * ss);
}

/// Writes nu_t (m^2/s) into the field fields::eddyViscosity (which must
/// exist) for owned fluid particles, 0 for boundary particles; ghosts are
/// not updated. Needs velocity, density and mass on ghosts. Returns the
/// largest value on this rank.
template <int Dim>
double computeSmagorinskyViscosity(ParticleSet<Dim>& particles, const NeighborLoop<Dim>& loop,
                                   const SmagorinskyModel& model);

}  // namespace nami
