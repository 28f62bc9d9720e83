#pragma once
// The pressure Poisson equation of the seed, eq. (9)-(13), row by row. One
// implementation serves both schemes: ISPH puts the rows in a matrix, EISPH
// applies them explicitly with the previous pressure (eq. 14). Nothing here is
// stored per pair, so the explicit scheme never holds a matrix.
//
// Rows, for owned particle i:
//   fluid    sum_j A_ij (P_i - P_j) = B_i                         (eq. 10)
//            A_ij = m_j (2/rho0) r_ij.grad W_ij / (r_ij^2 + eta^2)  (eq. 12)
//            B_i  = rho0/dt div u*_i + alpha (rho0 - rho_i)/dt^2    (eq. 13)
//            (with Scheme/Kernel Correction, div u*_i and r_ij.grad W_ij
//            corrected as operators/KernelCorrection.hpp states)
//   surface  P_i = 0  (the free surface: fluid with rho_i < beta rho0, or the
//            particles fields::freeSurface marks when the run has that field)
//   boundary P_b = sum_f w_bf P_f + c_b, Adami et al. (2012) eq. (27):
//            w_bf = W_bf / sum_f W_bf,  c_b = g.sum_f rho_f (x_b - x_f) W_bf / sum_f W_bf
//
// Without any surface or boundary row (a fluid filling a periodic box) the
// rows fix P only up to a constant, and they have a solution only if
// sum_i m_i B_i = 0 (m is the left null vector of the rows, as A_ij = m_j
// c_ij with c symmetric). prepare() then removes the mass-weighted mean of
// B, the part of the source that no pressure can meet: a closed box cannot
// change its volume. The solvers fix the constant (schemes/PressureLevel.hpp).
//
// Asked for them, prepare() also forms each fluid row's sum_j A_ij and
// sum_j A_ij P_j from the current pressure in the same pass over the pairs:
// all that EISPH's (first) sweep needs, so that it costs no pass of its own.
#include <vector>

#include "core/ParticleSet.hpp"
#include "operators/KernelCorrection.hpp"
#include "operators/NeighborLoop.hpp"

namespace nami {

enum class PressureRow : unsigned char { Fluid, Surface, Boundary };

template <int Dim>
struct PressurePoissonSettings {
  double referenceDensity = 1000.0;   ///< rho0
  double densityRelaxation = 0.0;     ///< alpha of eq. (9)
  double etaSquaredFactor = 0.01;     ///< eta^2 = factor * h^2
  double surfaceDensityRatio = 0.95;  ///< beta: fluid with rho < beta rho0 is surface
  Point<Dim> gravity{};
  /// div u* with the fluid rows' fields::gradientCorrection (KernelCorrection.hpp)
  bool correctedDivergence = false;
  /// A_ij with r_ij . Lbar_ij r_ij for r_ij^2 (fields::laplacianCorrection, KernelCorrection.hpp)
  bool correctedLaplacian = false;
};

template <int Dim>
class PressurePoisson {
 public:
  PressurePoisson(const PressurePoissonSettings<Dim>& settings, const Kernel<Dim>& kernel);

  /// Classifies the owned rows and computes B_i and c_b for this step. Needs
  /// the fields position, mass, kind, density and velocity (the predicted u*)
  /// valid on ghosts too.
  /// With `pressureSums`, also sum_j A_ij and sum_j A_ij P_j of the fluid
  /// rows, from the pressure field as it is (ghosts too).
  void prepare(ParticleSet<Dim>& particles, const NeighborList<Dim>& list, double dt, bool pressureSums = false,
               const PairGeometry<Dim>* pairs = nullptr);

  int numRows() const { return static_cast<int>(rows_.size()); }
  PressureRow row(int i) const { return rows_[i]; }
  /// B_i of a fluid row, c_b of a boundary row.
  double source(int i) const { return source_[i]; }
  /// Whether the last prepare() formed the sums below.
  bool hasPressureSums() const { return hasPressureSums_; }
  /// sum_j A_ij of fluid row i (when hasPressureSums()).
  double coefficientSum(int i) const { return coefficientSum_[i]; }
  /// sum_j A_ij P_j of fluid row i, P as at prepare() (when hasPressureSums()).
  double pressureSum(int i) const { return pressureSum_[i]; }
  /// Whether local particle j (owned or ghost) is an unknown of the system:
  /// a fluid particle at or above the surface density. Every other particle
  /// has a known pressure (P = 0 on the surface, the wall extrapolation).
  bool isUnknown(int j) const { return kind_(j) == fluidKind && !isSurface(j); }
  /// Whether fluid particle j (owned or ghost) is on the free surface.
  bool isSurface(int j) const { return marked_ ? surfaceMark_(j) != 0.0 : density_(j) < surfaceDensity_; }
  /// False when no rank has a surface or boundary row: P is then free up to a constant.
  bool hasDirichletRows() const { return hasDirichletRows_; }
  const PressurePoissonSettings<Dim>& settings() const { return settings_; }
  /// Bytes the rows hold on this rank: the per-row arrays (kind, B_i or
  /// c_b, the boundary normalisation and, when asked for, the pressure sums)
  /// and the neighbour loop.
  std::size_t bytes() const;
  /// Frees the rows (numRows() becomes 0) until the next prepare(): before a
  /// neighbour rebuild, which makes them stale and whose migration would hold
  /// them beside the fields it moves.
  void release();

  /// Calls visit(j, A_ij) for the neighbours of fluid row i.
  template <class Visit>
  void forEachFluidCoefficient(int i, Visit&& visit) const
  {
    loop_->forEachPair(i,
                       [&](int j, const double* rij, double r, double F) { visit(j, coefficient(i, j, rij, r, F)); });
  }

  /// Calls visit(j, w_bj) for the fluid neighbours of boundary row b (none
  /// when no fluid particle is inside the support: then P_b = c_b = 0).
  template <class Visit>
  void forEachBoundaryWeight(int b, Visit&& visit) const
  {
    const double inverse = boundaryInverseNorm_[b];
    if (inverse == 0.0) return;
    loop_->forEachValueAmong(b, IsFluid{kind_}, [&](int j, const double*, double, double W) { visit(j, W * inverse); });
  }

 private:
  static constexpr double fluidKind = static_cast<double>(ParticleKind::Fluid);
  using IsFluid = FluidNeighbours;  // a stored geometry's boundary rows serve it
  /// A_ij of eq. (12), r_ij^2 in its numerator the corrected r_ij . Lbar_ij r_ij
  /// with the Laplacian correction.
  double coefficient(int i, int j, const double* rij, double r, double F) const
  {
    const double r2 = r * r;
    return mass_(j) * twoOverRho0_ * F * pairWeight_(i, j, rij, r2) / (r2 + eta2_);
  }
  void removeUnsolvableSource(const ParticleSet<Dim>& particles);

  PressurePoissonSettings<Dim> settings_;
  const Kernel<Dim>& kernel_;
  double twoOverRho0_;
  double eta2_;
  std::vector<PressureRow> rows_;
  std::vector<double> source_;
  std::vector<double> boundaryInverseNorm_;
  std::vector<double> coefficientSum_;
  std::vector<double> pressureSum_;
  bool hasPressureSums_ = false;
  bool hasDirichletRows_ = true;
  std::unique_ptr<NeighborLoop<Dim>> loop_;
  LaplacianPairWeight<Dim> pairWeight_;
  double surfaceDensity_;
  ConstFieldView mass_;
  ConstFieldView kind_;
  ConstFieldView density_;
  bool marked_ = false;  ///< the particles carry fields::freeSurface
  ConstFieldView surfaceMark_;
};

}  // namespace nami
