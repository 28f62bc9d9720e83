#pragma once
// Forces on buildings: what the fluid exerts on the wall and dummy particles
// of each building (scene/TerrainBuildings.hpp; fields::building), as the
// reaction to the forces those particles exert on the fluid in the scheme's
// own pair terms (Newton's third law, pair by pair):
//
//   pressure  F_B = sum_{fluid i} sum_{j in B}  m_i g m_j (P_i / rho_i^2 + P_j / rho_j^2) grad_i W_ij
//             (the symmetric gradient of the projection's corrector, with its
//             lattice normalisation g = 1 / latticeGradientMoment);
//   viscous   F_B = - sum_{fluid i} sum_{j in B} m_i V_j 2 nu (r_ij . grad_i W_ij) / (r_ij^2 + eta^2) (u_i - u_j)
//             (Morris et al. 1997, the laminar part, as the predictor has it);
//   moment    M_B = sum_j (x_j - x_B) x f_j about the centre of the building's
//             base, x_B: the mean horizontal position of its particles at the
//             lowest of them.
//
// For a fluid at rest against a building the pressure force is the
// integral of the pressure over its wetted faces (hydrostatics: rho g d^2 W / 2
// on a face W wide under d of water). Each term is rounded to a fixed point
// (2^-24 of rho0 |g| dx^Dim, and of that times a metre for moments) and the
// integers are summed over the ranks, so the forces are the same to the bit at
// any rank count. Needs pressure, density, mass, velocity and position current
// on ghosts.
#include <array>
#include <vector>

#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/NeighborList.hpp"

namespace nami {

template <int Dim>
struct BuildingForce {
  std::array<double, Dim> pressure{}, viscous{};
  std::array<double, 3> moment{};  ///< of the total force; in 2D only its z component (out of the plane)
};

template <int Dim>
class BuildingForces {
 public:
  /// `buildings`: the number of building indices (tags 1 .. buildings);
  /// `forceUnit`: rho0 |g| dx^Dim; eta2: the viscosity's eta^2; nu: the
  /// laminar kinematic viscosity.
  BuildingForces(int buildings, double gradientScale, double nu, double eta2, double forceUnit);

  /// Collective; the same on every rank. The base centres are found at the first call.
  std::vector<BuildingForce<Dim>> measure(const ParticleSet<Dim>& particles, const NeighborList<Dim>& list,
                                          const Kernel<Dim>& kernel);

  const std::vector<Point<Dim>>& baseCentres() const { return centres_; }

 private:
  int buildings_;
  double scale_, nu_, eta2_, unit_;
  std::vector<Point<Dim>> centres_;
};

}  // namespace nami
