#include "multigrid_solver.hpp"

#include <BelosTypes.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_Exceptions.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <chrono>
#include <functional>
#include <iostream>
#include <sstream>

#include "granet/core/error.hpp"
#include "granet/solvers/rank_agreement.hpp"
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

void keep_only_given_type_parameters(Teuchos::ParameterList& merged_muelu, const Teuchos::ParameterList& given_muelu) {
  for (const std::string level : {"smoother", "coarse"}) {
    const std::string type = level + ": type", params = level + ": params";
    if (!given_muelu.isParameter(type)) continue;
    merged_muelu.remove(params, false);
    if (given_muelu.isSublist(params)) merged_muelu.sublist(params) = given_muelu.sublist(params);
  }
}

namespace {

using Clock = std::chrono::steady_clock;

/// The lines of a Teuchos parameter error that say what is wrong: MueLu's "Did you mean" line
/// if there is one, else the lines before Teuchos's listing of every valid parameter, without
/// the source locations and throw counters.
std::string parameter_error_summary(const std::string& what) {
  std::istringstream lines(what);
  std::string line, summary;
  bool listing = false;
  while (std::getline(lines, line)) {
    if (line.find("Did you mean") != std::string::npos) return line;
    listing = listing || line.find("The valid parameters") != std::string::npos;
    if (listing) continue;
    if (line.empty() || line.rfind("Throw ", 0) == 0 || line.find(".hpp:") != std::string::npos ||
        line.find(".cpp:") != std::string::npos)
      continue;
    summary += (summary.empty() ? "" : " ") + line;
  }
  return summary.empty() ? what : summary;
}

/// Runs the collective `step` (MueLu's set-up, Belos's iterations) on every rank and makes its
/// failure one error that every rank throws (rank_agreement.hpp), of the kind the exit status
/// tells: a parameter MueLu or Belos rejects is bad input, a breakdown of Belos numerical.
/// Those are thrown on every rank alike (the parameters are the same everywhere, and Belos
/// decides on reduced quantities), so every rank reaches the agreement; a failure on one rank
/// in the middle of a collective is finish_run's last resort (docs/errors.md). What the step
/// prints on std::cout (MueLu lists every valid name, with their distances to a misspelled
/// one) is held back and printed only if the step succeeds, so that it never precedes the one
/// error message nor breaks --json.
void agreed_collective(const tpetra::Comm& comm, const std::string& what, const std::function<void()>& step) {
  const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(&comm);
  GRANET_ASSERT(mpi, "multigrid: the communicator is not an MPI communicator");
  Failure mine;
  std::ostringstream held;
  std::streambuf* const out = std::cout.rdbuf(held.rdbuf());
  try {
    step();
  } catch (const Teuchos::Exceptions::InvalidParameter& e) {
    mine = {FailureKind::input, "solver parameters: " + what + ": " + parameter_error_summary(e.what()), comm.getRank()};
  } catch (const std::invalid_argument& e) {  // Belos's factory: no solver of that name
    mine = {FailureKind::input, "solver parameters: " + what + ": " + parameter_error_summary(e.what()), comm.getRank()};
  } catch (const Belos::BelosError& e) {
    mine = {FailureKind::numerical, what + ": " + e.what(), comm.getRank()};
  } catch (...) {
    mine = describe_failure(std::current_exception(), comm.getRank());
  }
  std::cout.rdbuf(out);
  if (!mine) std::cout << held.str();
  const Failure agreed = agree_on_failure(*mpi->getRawMpiComm(), mine);
  if (agreed) throw_failure(agreed);
}

class MultigridSolver final : public LinearSolver {
public:
  MultigridSolver(const network::ElasticSystem& system, const Packing& packing, const network::ContactNetwork& network,
                  const Teuchos::ParameterList& parameters)
      : k_tilde_(system.k_tilde),
        reduction_(packing, network, system),
        belos_solver_(parameters.get<std::string>("Belos Solver")) {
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
    agreed_collective(*k_tilde_->getComm(), "Multigrid (MueLu set-up)",
                      [&] { inner_ = make_iterative_solver(reduced_, iterative); });
  }

  SolveReport solve(const tpetra::MultiVector& b, tpetra::MultiVector& x) override {
    tpetra::MultiVector reduced_b(b, Teuchos::Copy);
    reduction_.to_reduced(reduced_b);
    SolveReport report;
    agreed_collective(*k_tilde_->getComm(), "Multigrid (Belos " + belos_solver_ + ")",
                      [&] { report = inner_->solve(reduced_b, x); });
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
  std::string belos_solver_;
  double setup_seconds_ = 0.0;
};

}  // namespace

std::unique_ptr<LinearSolver> make_multigrid_solver(const network::ElasticSystem& system, const Packing& packing,
                                                    const network::ContactNetwork& network,
                                                    const Teuchos::ParameterList& parameters) {
  return std::make_unique<MultigridSolver>(system, packing, network, parameters);
}

}  // namespace granet::solvers
