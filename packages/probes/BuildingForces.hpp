#pragma once
// Forces on buildings: what the fluid exerts on the wall and dummy particles
// of each building (scene/TerrainBuildings.hpp; BuildingTags below), as the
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

/// Which building a local particle belongs to: 1 + its index, 0 for none.
/// Terrain scenes tag their buildings' wall and dummy particles in
/// fields::building. A Tank's obstacle is building 1 without a field: its
/// particles are the wall and dummy ones inside its box, grown by a margin,
/// and they stand still; a field would cost 8 bytes on every particle of
/// the run for them.
template <int Dim>
class BuildingTags {
 public:
  /// The tags of fields::building.
  static BuildingTags field() { return BuildingTags(); }
  /// Building 1: the wall and dummy particles strictly inside [lower - margin, upper + margin].
  static BuildingTags box(const Point<Dim>& lower, const Point<Dim>& upper, double margin)
  {
    BuildingTags t;
    t.isBox_ = true;
    for (int a = 0; a < Dim; ++a) {
      t.lower_[a] = lower[a] - margin;
      t.upper_[a] = upper[a] + margin;
    }
    return t;
  }

  /// tag(j) for the local particles of one set of positions.
  class View {
   public:
    int operator()(int j) const
    {
      if (!tags_->isBox_) return static_cast<int>(field_(j));
      bool inside = kind_(j) != static_cast<double>(ParticleKind::Fluid);
      for (int a = 0; a < Dim && inside; ++a) inside = x_(j, a) > tags_->lower_[a] && x_(j, a) < tags_->upper_[a];
      return inside ? 1 : 0;
    }

   private:
    friend class BuildingTags;
    const BuildingTags* tags_ = nullptr;
    ConstFieldView field_, x_, kind_;
  };
  View on(const ParticleSet<Dim>& particles) const
  {
    View v;
    v.tags_ = this;
    if (isBox_) {
      v.x_ = particles.field(fields::position);
      v.kind_ = particles.field(fields::kind);
    } else {
      v.field_ = particles.field(fields::building);
    }
    return v;
  }

 private:
  bool isBox_ = false;
  Point<Dim> lower_{}, upper_{};
};

template <int Dim>
class BuildingForces {
 public:
  /// `buildings`: the number of building indices (tags 1 .. buildings);
  /// `forceUnit`: rho0 |g| dx^Dim; eta2: the viscosity's eta^2; nu: the
  /// laminar kinematic viscosity.
  BuildingForces(int buildings, double gradientScale, double nu, double eta2, double forceUnit,
                 const BuildingTags<Dim>& tags = BuildingTags<Dim>::field());

  /// Collective; the same on every rank. The base centres are found at the first call.
  std::vector<BuildingForce<Dim>> measure(const ParticleSet<Dim>& particles, const NeighborList<Dim>& list,
                                          const Kernel<Dim>& kernel);

  const std::vector<Point<Dim>>& baseCentres() const { return centres_; }

 private:
  int buildings_;
  double scale_, nu_, eta2_, unit_;
  BuildingTags<Dim> tags_;
  std::vector<Point<Dim>> centres_;
};

}  // namespace nami
