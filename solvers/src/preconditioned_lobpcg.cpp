// The lowest modes without a factorization: Anasazi LOBPCG on A itself (orthogonal to the
// structural kernel), preconditioned by one V-cycle of the moduli's multigrid hierarchy set up on
// A + sI. The hierarchy, the vectors and every product are distributed: nothing is gathered onto
// one rank, so it reaches networks whose factor no rank could hold (docs/modes.md, "Without a
// factorization").
#include <AnasaziBasicEigenproblem.hpp>
#include <AnasaziLOBPCGSolMgr.hpp>
#include <AnasaziTpetraAdapter.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Operator.hpp>

#include <chrono>
#include <optional>

#include "block_scaling.hpp"
#include "eigen_internals.hpp"
#include "granet/core/error.hpp"
#include "multigrid_solver.hpp"
#include "rigid_body_modes.hpp"
#include "solver_internals.hpp"

namespace granet::solvers::detail {
namespace {

using MV = tpetra::MultiVector;
using OP = Tpetra::Operator<double>;
using Clock = std::chrono::steady_clock;

/// Y = alpha (P A P + c (I - P)) X + beta Y, c = ||A||'s bound: the structural kernel moved to the
/// top of the spectrum. Anasazi fills a rank-deficient basis with random vectors, which P has
/// never seen; with A itself their kernel parts would be eigenvectors of eigenvalue 0, the
/// lowest, and come out as mechanisms.
class ProjectedMatrix final : public OP {
public:
  ProjectedMatrix(const Teuchos::RCP<const tpetra::CrsMatrix>& a, double kernel_eigenvalue, Projection projection)
      : a_(a), kernel_eigenvalue_(kernel_eigenvalue), projection_(std::move(projection)) {}
  Teuchos::RCP<const Tpetra::Map<>> getDomainMap() const override { return a_->getDomainMap(); }
  Teuchos::RCP<const Tpetra::Map<>> getRangeMap() const override { return a_->getRangeMap(); }
  void apply(const MV& x, MV& y, Teuchos::ETransp, double alpha, double beta) const override {
    MV projected(x, Teuchos::Copy), product(y.getMap(), x.getNumVectors());
    if (projection_) projection_(projected);
    a_->apply(projected, product);
    if (projection_) {
      projection_(product);
      // + c (x - P x)
      product.update(kernel_eigenvalue_, x, -kernel_eigenvalue_, projected, 1.0);
    }
    y.update(alpha, product, beta);
  }

private:
  Teuchos::RCP<const tpetra::CrsMatrix> a_;
  double kernel_eigenvalue_;
  Projection projection_;
};

/// Y = alpha (P D V D^T P + (I - P) / c) X + beta Y, V one V-cycle of MueLu on D^T (A - shift I) D and D the
/// block scaling of the moduli's multigrid (unit diagonal blocks; 6 unknowns per grain only:
/// with 3, or with "Block Scaling" false, the Chebyshev smoother scales by the diagonal itself). The shift (s = 1e-8 ||A||, as
/// the shift-and-invert's) makes the coarsest level non-singular: the global translations
/// are in A's kernel and in the near-null space, so the coarse matrix would hold them exactly.
/// The local modes of the structural kernel are eigenvectors of A + sI of eigenvalue s; the
/// block scaling makes them unit and P removes them from the output.
class MultigridPreconditioner final : public OP {
public:
  MultigridPreconditioner(const network::VibrationSystem& system, double shift, const Teuchos::ParameterList& multigrid,
                          double kernel_eigenvalue, Projection projection, OperatorStatistics& statistics)
      : kernel_eigenvalue_(kernel_eigenvalue), projection_(std::move(projection)), statistics_(statistics) {
    const auto start = Clock::now();
    const Teuchos::RCP<tpetra::CrsMatrix> shifted = shifted_copy(*system.matrix, shift);
    RigidBodyModes modes =
        rigid_body_modes(system.cell, system.position, system.dofs, system.layout, system.map, std::nullopt, &system.scale);
    if (system.dofs_per_grain() == 6 && multigrid.get<bool>("Block Scaling")) {
      scaling_.emplace(*shifted);
      scaling_->scale(*shifted);
      scaling_->to_scaled_solution(*modes.null_space);
    }
    Teuchos::ParameterList muelu = multigrid.sublist("MueLu");
    muelu.set("number of equations", system.dofs_per_grain());
    prepare_muelu_list(muelu, modes, *shifted);
    int levels = 0;
    agreed_collective(*system.map->getComm(), "Multigrid preconditioner (MueLu set-up)", false,
                      [&] { v_cycle_ = make_muelu_preconditioner(shifted, muelu, &levels); });
    statistics_.solver = "multigrid: one MueLu V-cycle of " + std::to_string(levels) + " level" + (levels == 1 ? "" : "s") +
                         " on A + sI" + (scaling_ ? ", block-scaled" : "");
    statistics_.setup_seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
  Teuchos::RCP<const Tpetra::Map<>> getDomainMap() const override { return v_cycle_->getDomainMap(); }
  Teuchos::RCP<const Tpetra::Map<>> getRangeMap() const override { return v_cycle_->getRangeMap(); }
  void apply(const MV& x, MV& y, Teuchos::ETransp, double alpha, double beta) const override {
    const auto start = Clock::now();
    MV projected(x, Teuchos::Copy), z(x.getMap(), x.getNumVectors());
    if (projection_) projection_(projected);
    MV r(projected, Teuchos::Copy);
    if (scaling_) scaling_->to_scaled_rhs(r);
    // Not an agreed step: the V-cycle's one-rank part (the coarsest level's KLU2 solve, of a
    // matrix factored at the set-up, which was agreed) has no failure of its own to report.
    v_cycle_->apply(r, z);
    if (scaling_) scaling_->from_scaled(z);
    if (projection_) {
      projection_(z);
      // + (x - P x) / c: the inverse of ProjectedMatrix's c on the kernel, so that what a random
      // fill brings of the kernel into the basis is in the preconditioned residuals too, where
      // the Rayleigh-Ritz step can remove it.
      z.update(1.0 / kernel_eigenvalue_, x, -1.0 / kernel_eigenvalue_, projected, 1.0);
    }
    y.update(alpha, z, beta);
    statistics_.applications += static_cast<long long>(x.getNumVectors());
    statistics_.apply_seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }

private:
  double kernel_eigenvalue_;
  Projection projection_;
  std::optional<BlockScaling> scaling_;
  Teuchos::RCP<OP> v_cycle_;
  OperatorStatistics& statistics_;
};

}  // namespace

class PreconditionedProblem {
public:
  Teuchos::RCP<ProjectedMatrix> a;
  Teuchos::RCP<MultigridPreconditioner> preconditioner;
  Projection projection;
  long long deflated_dimension = 0;
};

std::shared_ptr<PreconditionedProblem> make_preconditioned_problem(const network::VibrationSystem& system, double shift,
                                                                   const Teuchos::ParameterList& multigrid,
                                                                   Projection projection, long long deflated_dimension,
                                                                   OperatorStatistics& statistics) {
  auto out = std::make_shared<PreconditionedProblem>();
  out->a = Teuchos::rcp(new ProjectedMatrix(system.matrix, system.norm_bound, projection));
  out->preconditioner = Teuchos::rcp(new MultigridPreconditioner(system, shift, multigrid, system.norm_bound, projection, statistics));
  out->projection = std::move(projection);
  out->deflated_dimension = deflated_dimension;
  return out;
}

Teuchos::RCP<MV> preconditioned_vectors(const std::shared_ptr<PreconditionedProblem>& problem,
                                        const Teuchos::RCP<const MV>& aux, const EigenRequest& request) {
  const long long dimension = static_cast<long long>(problem->a->getDomainMap()->getGlobalNumElements()) -
                              problem->deflated_dimension - (aux == Teuchos::null ? 0 : static_cast<long long>(aux->getNumVectors()));
  GRANET_REQUIRE(request.nev < dimension, "LOBPCG: " + std::to_string(request.nev) + " modes do not fit in the " +
                                              std::to_string(dimension) +
                                              " unknowns outside the structural kernel; use --method dense for so small a network");
  // LOBPCG's basis holds three blocks (X, the preconditioned residuals, the directions): the
  // block is cut where they would not fit, as late runs of the search on a small network need.
  const int block = static_cast<int>(std::max<long long>(1, std::min<long long>(request.block_size, (dimension - 1) / 3)));
  Teuchos::RCP<MV> initial = initial_block(problem->a->getDomainMap(), block);
  if (problem->projection) problem->projection(*initial);
  auto eigenproblem = Teuchos::rcp(new Anasazi::BasicEigenproblem<double, MV, OP>(problem->a, initial));
  eigenproblem->setHermitian(true);
  eigenproblem->setNEV(request.nev);
  eigenproblem->setPrec(problem->preconditioner);
  if (aux != Teuchos::null && aux->getNumVectors() > 0) eigenproblem->setAuxVecs(aux);
  GRANET_ASSERT(eigenproblem->setProblem(), "Anasazi: the eigenproblem could not be set up");
  Teuchos::ParameterList p;
  p.set("Verbosity", static_cast<int>(Anasazi::Errors));
  p.set("Which", "SR");
  p.set("Block Size", block);
  // The residual ||A y - lambda y|| of a unit vector against an absolute bound (the caller's
  // tolerance times ||A||): a relative test would never pass on a mechanism (lambda ~ 0).
  p.set("Convergence Tolerance", request.tolerance);
  p.set("Relative Convergence Tolerance", false);
  p.set("Locking Tolerance", 0.1 * request.tolerance);
  p.set("Relative Locking Tolerance", false);
  p.set("Use Locking", true);
  p.set("Max Locked", request.nev);
  // Without the full orthogonalisation of [X H P], with Anasazi's recovery from a failed
  // Rayleigh-Ritz step: a converged block makes [X H P] nearly dependent, and with full
  // orthogonalisation its Cholesky factorization then fails for good (seen on the gear
  // mechanisms of a simple cubic crystal on 2 ranks).
  p.set("Full Ortho", false);
  p.set("Recover", true);
  p.set("Maximum Iterations", request.max_iterations);
  Anasazi::LOBPCGSolMgr<double, MV, OP> manager(eigenproblem, p);
  const Anasazi::ReturnType status = manager.solve();
  const Anasazi::Eigensolution<double, MV>& solution = eigenproblem->getSolution();
  require_converged(status == Anasazi::Converged, solution.numVecs, request,
                    "try a larger --max-restarts (LOBPCG iterations: 50 per restart) or a looser --tolerance");
  return solution.Evecs;
}

}  // namespace granet::solvers::detail
