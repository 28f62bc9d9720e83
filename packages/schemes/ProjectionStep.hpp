#pragma once
// One time step of the projection method, seed eqs. (4)-(8), shared by ISPH
// and EISPH; the PressureSolver is the only difference between them.
//
//   refreshNeighbours();  [the pair geometry, when stored]  computeDensity();  predictVelocity();
//   solvePressure();      correctVelocity(); wall contact; movePositions();
//   shiftParticles();     (only with a shifting coefficient)
#include <memory>

#include "core/Kernel.hpp"
#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "operators/EddyViscosity.hpp"
#include "operators/KernelCorrection.hpp"
#include "operators/NeighborLoop.hpp"
#include "operators/PairGeometry.hpp"
#include "operators/ParticleShifting.hpp"
#include "operators/PressurePoisson.hpp"
#include "operators/WallContact.hpp"
#include "schemes/PressureSolver.hpp"
#include "schemes/Scheme.hpp"

namespace nami {

template <int Dim>
struct ProjectionSettings {
  PressurePoissonSettings<Dim> poisson;
  double kinematicViscosity = 0.0;  ///< nu; no viscosity operator runs when 0
  double gradientScale = 1.0;       ///< 1 / latticeGradientMoment (see PressureGradient.hpp)
  /// Smagorinsky constant C_s of the SPS eddy viscosity (EddyViscosity.hpp); 0 = laminar only
  double smagorinskyConstant = 0.0;
  double particleSpacing = 0.0;     ///< dx, the filter width of the eddy viscosity
  ShiftingSettings shifting;        ///< Fickian particle shifting after each step (ParticleShifting.hpp); A = 0: none
  WallContactSettings wallContact;  ///< fluid kept from running into walls (WallContact.hpp); d = 0: none
  /// > 0: the free surface is (div r)_i < ratio Dim (FreeSurface.hpp) instead of rho_i < beta rho0
  double surfaceDivergenceRatio = 0.0;
  /// Kernel-gradient correction of the gradient, divergence and Laplacian
  /// (KernelCorrection.hpp); the PPE's own flags in `poisson` follow it.
  KernelCorrectionSettings kernelCorrection;
  /// Stored: the step's pair geometry formed once after the ghost refresh and
  /// read by every pair pass until the positions move (operators/PairGeometry.hpp).
  PairGeometryStorage pairGeometry = PairGeometryStorage::Recomputed;
};

template <int Dim>
class ProjectionStep {
 public:
  ProjectionStep(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain, const Kernel<Dim>& kernel,
                 const ProjectionSettings<Dim>& settings, std::unique_ptr<PressureSolver<Dim>> solver);

  /// Advances positions, velocities and pressure from t^n to t^n + dt.
  StepReport advance(double dt);

  /// Summation density (fluid) and rho0 (boundary) on owned rows and ghosts,
  /// the free-surface marks when the position divergence detects it, and the
  /// kernel-correction tensors when any correction is on.
  void computeDensity();

  /// Before the first step (and after a restart): density, and the boundary
  /// pressure extrapolated from the initial fluid pressure, so that the first
  /// step does not start against walls at P = 0.
  void initialize();

  /// After a restart: density, and the eddy viscosity's maximum from the
  /// checkpointed field (the checkpoint holds the pressure and nu_t).
  void resume();

  PressureSolver<Dim>& solver() { return *solver_; }
  const ParticleSet<Dim>& particles() const { return particles_; }
  /// Bytes the pressure step holds on this rank beyond the particle fields:
  /// the PPE rows (PressurePoisson) and the solver's own.
  std::size_t pressureBytes() const { return poisson_.bytes() + solver_->bytes(); }
  const ProjectionSettings<Dim>& settings() const { return settings_; }
  /// Bytes of the stored pair geometry on this rank (0 when recomputed).
  std::size_t pairGeometryBytes() const { return pairs_.bytes(); }
  /// The largest eddy viscosity formed in the last step on this rank, the one
  /// the next step uses (0 without a turbulence model).
  double largestEddyViscosity() const { return largestEddyViscosity_; }
  /// The particle shifts of all steps so far on this rank (accumulate(), ParticleShifting.hpp).
  const ShiftReport& shiftTotals() const { return shiftTotals_; }
  /// Fluid particle-steps on this rank whose velocity the wall contact changed.
  long wallContacts() const { return wallContacts_; }
  /// Fluid particle-steps on this rank whose kernel correction held an
  /// eigenvalue at the floor (KernelCorrection.hpp), and all fluid particle-steps corrected.
  const KernelCorrectionReport& kernelCorrectionTotals() const { return correctionTotals_; }

 private:
  bool turbulent() const { return settings_.smagorinskyConstant > 0.0; }
  SmagorinskyModel smagorinsky() const;
  bool refreshNeighbours();
  /// The pair loop of this step's passes: over the stored geometry while it is current.
  NeighborLoop<Dim> pairLoop() const;
  void predictVelocity(double dt);
  void movePositions(double dt);
  bool shiftParticles(double dt);

  ParticleSet<Dim>& particles_;
  ParticleDomain<Dim>& domain_;
  const Kernel<Dim>& kernel_;
  ProjectionSettings<Dim> settings_;
  PressurePoisson<Dim> poisson_;
  PairGeometry<Dim> pairs_;
  std::unique_ptr<PressureSolver<Dim>> solver_;
  int seenRebuilds_ = -1;
  double largestEddyViscosity_ = 0.0;
  long wallContacts_ = 0;
  ShiftReport shiftTotals_;
  KernelCorrectionReport correctionTotals_;
  double eta2_;             ///< eta^2 of the PPE and the viscous term
  double laplacianMoment_;  ///< Lambda(eta^2) of the lattice, for the Laplacian correction's floor
};

}  // namespace nami
