#pragma once
// How a scheme turns the pressure Poisson rows into P^{n+1}: the only thing
// in which ISPH and EISPH differ (seed section 2.4). Both leave the new
// pressure in the "pressure" field, owned rows and ghosts.
#include <string>

#include "core/ParticleSet.hpp"
#include "neighbors/ParticleDomain.hpp"
#include "operators/PressurePoisson.hpp"

namespace nami {

struct PressureSolveStats {
  int iterations = 0;     ///< Krylov iterations (ISPH) or explicit sweeps (EISPH)
  double residual = 0.0;  ///< relative residual reached (ISPH); 0 when not computed
};

template <int Dim>
class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  virtual std::string name() const = 0;
  /// `patternChanged`: the neighbour lists were rebuilt since the last call.
  virtual PressureSolveStats solve(ParticleSet<Dim>& particles, ParticleDomain<Dim>& domain,
                                   const PressurePoisson<Dim>& rows, bool patternChanged) = 0;
  /// Whether solve() reads the rows' pressure sums (PressurePoisson::prepare).
  virtual bool usesPressureSums() const { return false; }
  /// Bytes this solver holds on this rank beyond the particle fields (matrix,
  /// preconditioner, Krylov and scratch vectors).
  virtual std::size_t bytes() const = 0;
  /// Frees what the next solve() makes again anyway after a neighbour
  /// rebuild (scratch sized by the old rows), before that rebuild.
  virtual void releaseForRebuild() {}
};

}  // namespace nami
