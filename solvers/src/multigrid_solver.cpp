#include "multigrid_solver.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <chrono>

#include "rigid_body_modes.hpp"
#include "solver_internals.hpp"
#include "structural_reduction.hpp"

namespace granet::solvers {

Teuchos::ParameterList default_multigrid_parameters() {
  Teuchos::ParameterList p("Multigrid");
  p.set("Belos Solver", "Block CG", "any Belos::SolverFactory name; Block CG solves the six columns together");
  Teuchos::ParameterList& belos = p.sublist("Belos");
  belos.set("Convergence Tolerance", 1e-12);
  belos.set("Maximum Iterations", 5000);
  belos.set("Block Size", 6);
  // Smoothed aggregation tuned on replicated DH and LL packings (docs/benchmarks.md).
  Teuchos::ParameterList& muelu = p.sublist("MueLu");
  muelu.set("verbosity", "none");
  muelu.set("number of equations", 6);
  muelu.set("problem: symmetric", true);
  muelu.set("multigrid algorithm", "sa");
  muelu.set("aggregation: type", "uncoupled");
  muelu.set("aggregation: drop tol", 0.0);
  muelu.set("coarse: max size", 3000);
  muelu.set("smoother: type", "CHEBYSHEV");
  muelu.sublist("smoother: params").set("chebyshev: degree", 2);
  muelu.set("repartition: enable", false);
  // Not Amesos2 KLU2 on the coarsest level: on a matrix distributed over 2 ranks it solves wrongly
  // in Trilinos 13.2 (docs/solvers.md), which left CG stalling at a residual of 1e-1 on 2 ranks.
  muelu.set("coarse: type", "RELAXATION");
  muelu.sublist("coarse: params").set("relaxation: type", "Symmetric Gauss-Seidel");
  muelu.sublist("coarse: params").set("relaxation: sweeps", 4);
  return p;
}

namespace {

using Clock = std::chrono::steady_clock;

class MultigridSolver final : public LinearSolver {
public:
  MultigridSolver(const network::ElasticSystem& system, const Packing& packing, const network::ContactNetwork& network,
                  const Teuchos::ParameterList& parameters)
      : k_tilde_(system.k_tilde), reduction_(packing, network, system) {
    const auto start = Clock::now();
    reduced_ = reduction_.reduce(*k_tilde_);
    detail::RigidBodyModes modes = detail::rigid_body_modes(packing, system);
    reduction_.to_reduced(*modes.null_space);
    setup_seconds_ = std::chrono::duration<double>(Clock::now() - start).count();  // MueLu's own is inner_'s
    // The generic Belos driver with MueLu, given what MueLu cannot find itself.
    Teuchos::ParameterList iterative = parameters;
    iterative.set("Preconditioner", "muelu");
    Teuchos::ParameterList& user = iterative.sublist("MueLu").sublist("user data");
    user.set("Nullspace", modes.null_space);
    user.set("Coordinates", modes.coordinates);
    inner_ = make_iterative_solver(reduced_, iterative);
  }

  SolveReport solve(const tpetra::MultiVector& b, tpetra::MultiVector& x) override {
    tpetra::MultiVector reduced_b(b, Teuchos::Copy);
    reduction_.to_reduced(reduced_b);
    SolveReport report = inner_->solve(reduced_b, x);
    reduction_.from_reduced(x);
    report.name = "multigrid:" + report.name.substr(report.name.find(':') + 1) + ", " +
                  std::to_string(reduction_.removed_modes()) + " structural modes removed";
    report.setup_seconds += setup_seconds_;
    report.residual = relative_residual(*k_tilde_, x, b);  // of the answer, on the original system
    return report;
  }

private:
  Teuchos::RCP<const tpetra::CrsMatrix> k_tilde_;
  detail::StructuralReduction reduction_;
  Teuchos::RCP<tpetra::CrsMatrix> reduced_;
  std::unique_ptr<LinearSolver> inner_;
  double setup_seconds_ = 0.0;
};

}  // namespace

std::unique_ptr<LinearSolver> make_multigrid_solver(const network::ElasticSystem& system, const Packing& packing,
                                                    const network::ContactNetwork& network,
                                                    const Teuchos::ParameterList& parameters) {
  return std::make_unique<MultigridSolver>(system, packing, network, parameters);
}

}  // namespace granet::solvers
