#pragma once
// ISPH: the semi-implicit pressure of the seed, eq. (11), solved for
// P^{n+1} as one sparse system (schemes/PressureMatrix.hpp: the Dirichlet
// columns eliminated, symmetric positive definite) with a Belos solver from
// Belos::SolverFactory, preconditioned by Ifpack2 (Ifpack2::Factory) or by
// MueLu's algebraic multigrid. The "Linear Solver" and "Preconditioner"
// sublists pass Trilinos' own parameter names straight through. The graph
// and the preconditioner's symbolic set-up are rebuilt only when the
// neighbour lists were; every other step writes the new values in place and
// refreshes only the preconditioner's numeric set-up.
#include <memory>

#include <Teuchos_ParameterList.hpp>

#include "schemes/PressureSolver.hpp"

namespace nami {

/// MueLu's parameters when the deck names MueLu without its sublist: plain
/// (unsmoothed) aggregation, which keeps every coarse matrix a weakly
/// diagonally dominant M-matrix, with a Chebyshev smoother bounded by the
/// Gershgorin bound 2 on every level (PressureMatrix.hpp; doc/theory.md section 4).
Teuchos::ParameterList defaultMueLuParameters();

template <int Dim>
class IsphSolver : public PressureSolver<Dim> {
 public:
  /// linearSolver: "Type" (a Belos solver name) plus Belos parameters;
  /// preconditioner: "Type" (an Ifpack2 name, "MueLu" or "None") plus Ifpack2
  /// parameters, or MueLu's in its sublist "MueLu".
  IsphSolver(const Teuchos::ParameterList& linearSolver, const Teuchos::ParameterList& preconditioner,
             bool clampNegative);
  ~IsphSolver() override;
  std::string name() const override { return "ISPH"; }
  PressureSolveStats solve(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain, const PressurePoisson<Dim>& rows,
                           bool patternChanged) override;
  /// Bytes held on this rank: the matrix and its slot table (counted), the
  /// Krylov vectors and the preconditioner (estimated from their kind).
  std::size_t bytes() const override;
  /// Drops the matrix, the preconditioner and the Krylov solver's problem.
  void releaseForRebuild() override;

 private:
  struct Trilinos;
  std::unique_ptr<Trilinos> t_;
  bool clampNegative_;
};

}  // namespace nami
