#pragma once
// The flow a scene starts with: the "Initial Velocity" of the Scene sublist
// (at rest, uniform, or Taylor-Green) and the Taylor-Green choice of its
// "Initial Pressure".
//
// Taylor-Green vortex (Taylor & Green 1937) on the Block [x0, x0 + L] x
// [y0, y0 + L] (a square in the first two axes; uniform along z in 3D), with
// k = 2 pi / L, x' = x - x0, y' = y - y0 and e(t) = exp(-2 nu k^2 t):
//   u = -U cos(k x') sin(k y') e(t),   v = U sin(k x') cos(k y') e(t)
//   p = -(rho0 U^2 / 4) (cos 2k x' + cos 2k y') e(t)^2
// an exact solution of the incompressible Navier-Stokes equations in a
// periodic box of side L; its pressure has zero mean. The scene sets t = 0.
#include <Teuchos_ParameterList.hpp>

#include "core/ParticleSet.hpp"

namespace nami {

/// Declares "Initial Velocity", "Uniform Velocity" and the "Taylor-Green" sublist in `scene`.
void declareInitialFlowParameters(Teuchos::ParameterList& scene, int dim);

/// Throws InputError when Initial Velocity or Initial Pressure is Taylor-Green
/// but the scene is not a Block that is square in its first two axes.
void requireInitialFlowFits(const Teuchos::ParameterList& sceneList);

/// Sets the uniform or Taylor-Green velocity and/or the Taylor-Green pressure
/// on the owned fluid particles, as the scene asks; leaves other choices to
/// the caller.
template <int Dim>
void setInitialFlow(ParticleSet<Dim>& particles, const Teuchos::ParameterList& sceneList);

}  // namespace nami
