#pragma once
// EISPH: the fully explicit pressure of the seed, eq. (14), after Barcarolo
// et al. (2014): P_i^{n+1} = (B_i + sum_j A_ij P_j^n) / sum_j A_ij, one
// Jacobi sweep from the previous pressure. No matrix and no Krylov vectors
// exist; `sweeps` > 1 repeats the sweep (a research knob, default 1). The
// first sweep takes both sums from the rows (formed in their pass over the
// pairs); each further sweep makes a pass of its own.
#include "schemes/PressureSolver.hpp"

namespace nami {

template <int Dim>
class EisphSolver : public PressureSolver<Dim> {
 public:
  EisphSolver(int sweeps, bool clampNegative) : sweeps_(sweeps), clampNegative_(clampNegative) {}
  std::string name() const override { return "EISPH"; }
  bool usesPressureSums() const override { return true; }
  PressureSolveStats solve(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain, const PressurePoisson<Dim>& rows,
                           bool patternChanged) override;
  /// One scratch value per row: no matrix, no Krylov vectors.
  std::size_t bytes() const override { return next_.capacity() * sizeof(double); }
  void releaseForRebuild() override { next_ = std::vector<double>(); }

 private:
  int sweeps_;
  bool clampNegative_;
  std::vector<double> next_;
};

}  // namespace nami
