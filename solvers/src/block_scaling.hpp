#pragma once
// Private to solvers/. The symmetric block-diagonal scaling of the multigrid path: per grain
// the 6x6 diagonal block K_ii = L_i L_i^T (Cholesky) and D_i = L_i^-T, so that
// K'' = D^T K D has the identity as every diagonal block. A polynomial smoother on K''
// (Chebyshev on its unit diagonal) is then a block-Jacobi one on K: a grain's translations and
// rotations, strongly coupled through its lever arms, are relaxed together, at the cost of
// sparse products instead of Ifpack2's per-block containers (docs/benchmarks.md, "Block
// scaling and the largest networks"). The systems are equivalent: K x = b  <=>
// K'' y = D^T b,  x = D y; Belos's stopping test is then on the scaled residual D^T r.
#include <vector>

#include <Eigen/Core>

#include "granet/network/tpetra_types.hpp"

namespace granet::solvers::detail {

class BlockScaling {
public:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  /// The factors of the diagonal blocks of `a`, whose rows on each rank are whole grains (six
  /// consecutive rows each) and whose domain map is its row map. A block that is not positive
  /// definite, or whose Cholesky pivot somewhere falls below 1e-12 of its diagonal entry (a
  /// nearly dependent direction: a mode the structural reduction did not remove), keeps
  /// D_i = diag(K_ii)^-1/2 where that is positive, 1 elsewhere.
  explicit BlockScaling(const tpetra::CrsMatrix& a);

  /// a <- D^T a D in place (collective: the column grains' D_j come from their owners).
  void scale(tpetra::CrsMatrix& a) const;
  /// b <- D^T b (right-hand sides).
  void to_scaled_rhs(tpetra::MultiVector& b) const;
  /// x <- D^-1 x (solutions and near-null vectors into the scaled unknowns).
  void to_scaled_solution(tpetra::MultiVector& x) const;
  /// y <- D y (scaled solutions back).
  void from_scaled(tpetra::MultiVector& y) const;
  /// Grains of this rank whose diagonal block was not (clearly) positive definite.
  std::size_t indefinite_blocks() const { return indefinite_; }

private:
  enum class Action { rhs, to_scaled, from_scaled };
  void apply(tpetra::MultiVector& v, Action action) const;
  Matrix6 d(std::size_t grain) const;  ///< D_i = L_i^-T

  std::vector<Matrix6> factor_;  ///< L_i^T per owned grain (local block order): D_i^-1, upper triangular
  std::size_t indefinite_ = 0;
};

}  // namespace granet::solvers::detail
