#pragma once
// ISPH's linear system for P^{n+1}, seed eq. (11), as a Tpetra::CrsMatrix on
// the owned particles. The unknowns are the interior fluid pressures; the
// Dirichlet values (P = 0 on the free surface, the wall and dummy pressures
// held at their current values) are known, and their columns are moved into
// the right-hand side:
//
//   fluid row i:  sum_{j unknown} A_ij (P_i - P_j) + sum_{j Dirichlet} A_ij P_i
//                 = -B_i + ... , stored negated with a positive diagonal:
//                 (-sum_j A_ij) P_i + sum_{j unknown} A_ij P_j = -B_i - sum_{j Dirichlet} A_ij P_j
//   other rows:   P_i = (the Dirichlet value), an identity row with no coupling.
//
// A_ij = m_j c_ij with c symmetric and negative (eq. 12), so with equal
// masses the matrix is symmetric, and an M-matrix whose fluid block is
// positive definite wherever a Dirichlet row is in reach: CG applies, and
// algebraic multigrid. One Jacobi iteration from the current pressure is
// exactly EISPH's update, eq. (14).
//
// The graph holds each row's neighbour list plus the diagonal, sorted by
// column, with the particles' halo Import as the column Import; it lasts as
// long as the neighbour lists. Each step only rewrites the values in place.

#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsMatrix_fwd.hpp>
#include <Tpetra_MultiVector_fwd.hpp>

#include "core/ParticleSet.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/PressurePoisson.hpp"

namespace nami {

template <int Dim>
class PressureMatrix {
 public:
  using Matrix = Tpetra::CrsMatrix<double, LocalIndex, GlobalId>;
  using MultiVector = typename ParticleSet<Dim>::MultiVector;

  PressureMatrix();
  ~PressureMatrix();

  /// The graph of the current neighbour lists (call again after every rebuild).
  void buildPattern(const ParticleSet<Dim>& particles, const NeighborList<Dim>& list);
  /// Values and right-hand side of this step's rows; the Dirichlet values are
  /// the pressure field as it is (ghosts too). The pattern must be current.
  void assemble(const ParticleSet<Dim>& particles, const PressurePoisson<Dim>& rows);

  bool hasPattern() const;
  /// Frees the matrix and the right-hand side: hasPattern() is false until
  /// the next buildPattern().
  void release();
  const Teuchos::RCP<Matrix>& matrix() const { return matrix_; }
  const Teuchos::RCP<MultiVector>& rightHandSide() const { return rhs_; }
  /// Bytes of the matrix (values, columns, row offsets) and the right-hand side.
  std::size_t bytes() const;

 private:
  Teuchos::RCP<Matrix> matrix_;
  Teuchos::RCP<MultiVector> rhs_;
};

}  // namespace nami
