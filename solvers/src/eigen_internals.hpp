#pragma once
// Private to solvers/: the eigensolver back ends behind compute_modes().
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "granet/network/tpetra_types.hpp"
#include "granet/solvers/vibration_modes.hpp"

namespace Teuchos {
class ParameterList;
}

namespace granet::solvers::detail {

/// Every eigenpair of the symmetric A, gathered onto rank 0 and solved by LAPACK dsyevd.
/// `values` (ascending) on every rank; `vectors` (columns) on rank 0 only.
struct DenseEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  Eigen::MatrixXd matrix;  ///< rank 0: A itself, dense (for residuals)
};
DenseEigen dense_eigen(const tpetra::CrsMatrix& a);

/// The dense path of compute_modes() (dense_modes.cpp): every mode of A, the zero modes
/// apart, the mechanisms. Collective; `out` the same on every rank.
void dense_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel, const ModesOptions& options,
                 ModeSpectrum& out);

/// One Anasazi run.
struct EigenRequest {
  EigenMethod method = EigenMethod::krylov_schur;
  int nev = 20;
  double shift = 0.0;            ///< the operator is (A - shift I)^-1 (the preconditioner's A - shift I)
  bool definite = true;          ///< A - shift I positive definite (CHOLMOD), or not (KLU2)
  int block_size = 1;
  /// Shift and invert: relative to the inverted operator's eigenvalue; preconditioned LOBPCG:
  /// the absolute residual ||A y - lambda y|| of a unit y.
  double tolerance = 1e-12;
  int max_restarts = 500;
  int max_iterations = 25000;    ///< LOBPCG
};

/// What the shift-and-invert operator (or the preconditioner) cost.
struct OperatorStatistics {
  std::string solver;          ///< the direct solver's name ("direct:cholmod", "direct:mumps (...)"), or the preconditioner's
  long long applications = 0;  ///< vectors (columns) the inverse (or the preconditioner) was applied to
  long long refinement_steps = 0;
  double setup_seconds = 0.0;  ///< the factorization's (or the preconditioner's set-up)
  double apply_seconds = 0.0;
};

/// In place, v <- P v for the projector P off an invariant subspace of A of `deflated_dimension`.
using Projection = std::function<void(tpetra::MultiVector&)>;

/// The projector off the structural kernel, applied with its structure (StructuralProjector).
Projection structural_projection(const network::VibrationSystem& system, const network::StructuralKernel& kernel);

/// P (A - shift I)^-1 P, factored once and applied by one solve with the factors; P from
/// `projection` (may be empty). `factorization`: "cholmod" (on rank 0: CHOLMOD when definite,
/// KLU2 otherwise) or "mumps" (distributed: SYM = 1 when definite, 2 otherwise). Opaque here;
/// Anasazi sees a Tpetra::Operator.
class ShiftInvert;
std::shared_ptr<ShiftInvert> make_shift_invert(const Teuchos::RCP<const tpetra::CrsMatrix>& a, double shift, bool definite,
                                               const std::string& factorization, Projection projection,
                                               long long deflated_dimension, OperatorStatistics& statistics);

/// The `nev` eigenvectors of `op` of largest magnitude, orthogonal to its deflated space and to
/// `aux` (orthonormal columns, may be null), as the columns of a MultiVector on A's row map.
Teuchos::RCP<tpetra::MultiVector> shift_invert_vectors(const std::shared_ptr<ShiftInvert>& op,
                                                      const Teuchos::RCP<const tpetra::MultiVector>& aux,
                                                      const EigenRequest& request);

/// A's lowest eigenvectors outside its deflated space without a factorization: Anasazi LOBPCG
/// on P A P + c (I - P) preconditioned by one multigrid V-cycle on A - shift I
/// (preconditioned_lobpcg.cpp). Opaque here.
class PreconditionedProblem;
/// `multigrid`: the "Multigrid" sublist of the solver parameters ("MueLu", "Block Scaling").
std::shared_ptr<PreconditionedProblem> make_preconditioned_problem(const network::VibrationSystem& system, double shift,
                                                                   const Teuchos::ParameterList& multigrid,
                                                                   Projection projection, long long deflated_dimension,
                                                                   OperatorStatistics& statistics);

/// The `nev` lowest eigenvectors of the problem's P A P outside its deflated space and `aux`.
Teuchos::RCP<tpetra::MultiVector> preconditioned_vectors(const std::shared_ptr<PreconditionedProblem>& problem,
                                                        const Teuchos::RCP<const tpetra::MultiVector>& aux,
                                                        const EigenRequest& request);

/// A copy of `a` with `shift` subtracted from its diagonal (every row must hold its diagonal).
Teuchos::RCP<tpetra::CrsMatrix> shifted_copy(const tpetra::CrsMatrix& a, double shift);

/// `block` columns of hashed_uniform values on `map` (the same whatever the number of ranks).
Teuchos::RCP<tpetra::MultiVector> initial_block(const Teuchos::RCP<const tpetra::Map>& map, int block);

/// Throws NumericalError unless Anasazi converged with at least request.nev pairs; `advice`
/// ends the message.
void require_converged(bool converged, int found, const EigenRequest& request, const std::string& advice);

/// A deterministic pseudo-random value in [-0.5, 0.5) of a global row and a column, the same
/// whatever the number of ranks.
double hashed_uniform(long long row, int column, unsigned seed);

}  // namespace granet::solvers::detail
