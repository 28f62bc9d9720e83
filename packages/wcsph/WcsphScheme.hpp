#pragma once
// Weakly compressible SPH, the method of DualSPHysics and most open SPH codes,
// on Nami's kernels, walls, neighbour search and probes, so that the
// verification suite compares the seed's schemes with what users would pick
// instead. Per step (one evaluation of the interactions):
//
//   P_i = Tait(rho_i)                                        (TaitEquation.hpp)
//   walls: P_w = (sum_f P_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
//          rho_w = Tait^-1(P_w)                                 (Adami et al. 2012)
//   du_i/dt = - sum_j m_j (P_i + P_j) / (rho_i rho_j) grad_i W_ij
//             + sum_j m_j alpha h c0 (u_ij . r_ij) / (rho_ij (r_ij^2 + eta^2)) grad_i W_ij   [u_ij . r_ij < 0]
//             + sum_j V_j 2 nu (r_ij . grad W_ij) / (r_ij^2 + eta^2) u_ij + g
//   drho_i/dt = sum_j m_j u_ij . grad_i W_ij
//             + 2 delta h c0 sum_{j fluid} (rho_j - rho_i - rho^H_ji) (r_ji . grad_i W_ij) / r_ij^2 V_j
//
// The pressure term is DualSPHysics' (Dominguez et al. 2022); the viscosity
// Monaghan's artificial one (alpha, Monaghan 1992) beside Morris' laminar
// one (Physics/Kinematic Viscosity, as the other schemes); the density
// diffusion is the delta-SPH term of Molteni & Colagrossi (2009) with the
// hydrostatic correction of Fourtakas et al. (2019): rho^H_ji = rho0
// ((1 + rho0 g (z_i - z_j) / B)^(1/gamma) - 1), between fluid particles only.
// Walls are still (u = 0). Time integration is Verlet's as in DualSPHysics
// (Monaghan 1989): u^{n+1} = u^{n-1} + 2 dt a^n, x^{n+1} = x^n + dt u^n +
// dt^2/2 a^n, rho^{n+1} = rho^{n-1} + 2 dt D^n, with an Euler step
// (u^n + dt a^n, rho^n + dt D^n) every Verlet Euler Interval steps to keep
// the two sequences from decoupling. The time step is DualSPHysics':
// dt <= CFL min(sqrt(h / |a|_max), h / (c0 + |u|_max)), with the acceleration
// and speed of the last step (timeStepLimit()).
#include <memory>

#include "schemes/Scheme.hpp"
#include "wcsph/TaitEquation.hpp"

namespace nami {

struct WcsphSettings {
  TaitEquation state;
  double densityDiffusion = 0.1;     ///< delta
  double artificialViscosity = 0.0;  ///< alpha
  double kinematicViscosity = 0.0;   ///< nu
  double etaSquaredFactor = 0.01;    ///< eta^2 = factor h^2
  double cflNumber = 0.2;            ///< of the acoustic and force limits
  int eulerInterval = 40;            ///< every this many steps an Euler step
  /// A fluid particle whose density leaves [lower, upper] rho0 is excluded
  /// from the run (DualSPHysics' RhopOut); lower = upper = 0 keeps every one.
  double densityLower = 0.7;
  double densityUpper = 1.3;
};

template <int Dim>
class WcsphScheme : public Scheme<Dim> {
 public:
  WcsphScheme(const SchemeSetup<Dim>& setup, const WcsphSettings& settings);

  std::string name() const override { return "WCSPH"; }
  void initialize() override;
  void resume(const SchemeScalars& scalars) override;
  /// The step count (for the Euler steps) and the last step's largest acceleration and speed (for dt).
  SchemeScalars checkpointScalars() const override;
  StepReport advance(double dt) override;
  /// Their Verlet history: the previous velocity and density are the present ones.
  void becameFluid(const std::vector<int>& owned) override;
  /// Collective: CFL min(sqrt(h / |a|_max), h / (c0 + |u|_max)) from the last step.
  double timeStepLimit() const override;
  std::size_t bytes() const override { return acceleration_.capacity() * sizeof(double); }
  SummaryEntries summary() const override;

 private:
  bool refreshNeighbours();
  void applyEquationOfState();
  void extrapolateWallPressure();
  void computeRates();
  /// Moves the owned fluid particles whose density left the limits beyond the
  /// domain box on a non-periodic axis, at rest at rho0, so that the next
  /// rebuild removes them (as a particle leaving the domain); counts them.
  void excludeOutOfRange();
  /// Collective: the particles excluded so far, over all ranks.
  GlobalId excludedTotal() const;

  ParticleSet<Dim>& particles_;
  ParticleDomain<Dim>& domain_;
  const Kernel<Dim>& kernel_;
  WcsphSettings settings_;
  Point<Dim> gravity_;
  long steps_ = 0;
  double largestAcceleration_ = 0.0;  ///< |a|_max on this rank, last step
  double largestSpeed_ = 0.0;         ///< |u|_max on this rank, last step
  GlobalId excluded_ = 0;             ///< fluid particles excluded by their density on this rank
  /// a_i (Dim per row) and D_i of the owned rows.
  std::vector<double> acceleration_;
  std::vector<double> densityRate_;
};

}  // namespace nami
