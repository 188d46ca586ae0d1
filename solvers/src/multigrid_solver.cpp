#include "multigrid_solver.hpp"

#include <BelosTypes.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_Exceptions.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <chrono>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>

#include "granet/core/error.hpp"
#include "granet/network/rank_agreement.hpp"
#include "block_scaling.hpp"
#include "rigid_body_modes.hpp"
#include "root_gather.hpp"
#include "solver_internals.hpp"
#include "structural_reduction.hpp"

namespace granet::solvers {

Teuchos::ParameterList default_multigrid_parameters() {
  Teuchos::ParameterList p("Multigrid");
  p.set("Belos Solver", "Block CG", "any Belos::SolverFactory name; Block CG solves the six columns together");
  p.set("Block Scaling", true, "solve D^T K D y = D^T b with D_i = L_i^-T, K_ii = L_i L_i^T: unit diagonal blocks");
  Teuchos::ParameterList& belos = p.sublist("Belos");
  belos.set("Convergence Tolerance", 1e-12);
  belos.set("Maximum Iterations", 5000);
  belos.set("Block Size", 6);
  // Aggregation multigrid tuned on replicated DHi and LLi packings (docs/benchmarks.md, "Tuning
  // the multigrid path" and "Block scaling and the largest networks").
  Teuchos::ParameterList& muelu = p.sublist("MueLu");
  muelu.set("verbosity", "none");
  muelu.set("number of equations", 6);
  muelu.set("problem: symmetric", true);
  // Smoothed aggregation below the finest level only. The finest transfer keeps the tentative
  // prolongator (damping 0: six columns per aggregate, six entries a row), since smoothing it,
  // A P's fill, made the set-up's memory peak (18.9 against 12.8 kB a grain at 10^5, DHi);
  // the coarser transfers are smoothed, on levels a tenth the size and less. With the coarse
  // correction scaled by 1.6 (below 2, so the V-cycle stays symmetric positive definite for
  // block CG), the dense DHi replicas took 22, 26, 26, 27 iterations from 4000 to 10^6 grains,
  // where unsmoothed aggregation everywhere took 23, 31, 39, 57; the loose LLi ones 70, 92, 93
  // against 69, 89, 90. Peak memory on one rank the same at 10^6 grains (11 814 against 11 821
  // MB, DHi), on two at 10^5 3-9 % more (docs/benchmarks.md, "Iterations at scale").
  // "rap: triple product" false is MueLu's default for sa, set here all the same: its
  // "unsmoothed" algorithm turns it on, level lists inherit it, and with a smoothed level the
  // triple product crashed in MueLu 13.2 (Tpetra's mult_R_A_P).
  muelu.set("multigrid algorithm", "sa");
  muelu.sublist("level 1").set("sa: damping factor", 0.0);
  muelu.set("rap: triple product", false);
  muelu.set("transpose: use implicit", true);
  muelu.set("coarse grid correction scaling factor", 1.6);
  muelu.set("aggregation: type", "uncoupled");
  muelu.set("aggregation: drop tol", 0.0);
  // Chebyshev on the block-scaled matrix (Block Scaling above): a polynomial in D^T K D, i.e.
  // in (block-diag K)^-1 K, so each grain's 6 unknowns are relaxed together — a grain's
  // translations and rotations are strongly coupled through its lever arms, which a point
  // smoother on K does not see (439 iterations against 85 with block Gauss-Seidel on LLi, 2000
  // grains). Chebyshev needs only sparse products on the six columns at once, where Ifpack2's
  // block Gauss-Seidel works block by block through its containers: at 16 000 grains (with
  // smoothed aggregation) degree 3 took 90 iterations in 16 s where block Gauss-Seidel took 142
  // in 31 s (LLi), 17 in 3.5 s against 27 in 6.7 s (DHi); with unsmoothed aggregation 87 in
  // 10.4 s and 29 in 4.4 s (docs/benchmarks.md, "Block scaling and the largest networks").
  // Without the block scaling this is a point smoother: set another with "Block Scaling" false.
  muelu.set("smoother: type", "CHEBYSHEV");
  Teuchos::ParameterList& smoother = muelu.sublist("smoother: params");
  smoother.set("chebyshev: degree", 3);
  // The coarsest level small, gathered onto one rank and factored there: Amesos2 KLU2 on a
  // matrix distributed over 2 ranks solves wrongly in Trilinos 13.2 (docs/solvers.md), on one
  // rank it is exact. MueLu moves a level to fewer ranks where it has fewer than "min rows per
  // proc" rows per rank, so with that above "coarse: max size" the coarsest is on one rank.
  muelu.set("coarse: max size", 500);
  muelu.set("coarse: type", "KLU2");
  muelu.set("repartition: enable", true);
  muelu.set("repartition: start level", 1);
  muelu.set("repartition: min rows per proc", 800);
  return p;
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

}  // namespace

namespace detail {

/// Runs the collective `step` (MueLu's set-up, Belos's iterations) on every rank and makes its
/// failure one error that every rank throws (rank_agreement.hpp), of the kind the exit status
/// tells: a parameter MueLu or Belos rejects is bad input, a breakdown of Belos numerical.
/// Those are thrown on every rank alike (the parameters are the same everywhere, and Belos
/// decides on reduced quantities), so every rank reaches the agreement; a failure on one rank
/// in the middle of a collective is finish_run's last resort (docs/errors.md). What the step
/// prints on std::cout is held back and printed only if `show_output` and the step succeeded,
/// so that it never precedes the one error message nor breaks --json: MueLu lists every valid
/// name with its distance to a misspelled one, and Ifpack2's block relaxation lists its
/// parameters, whatever the verbosity.
void agreed_collective(const tpetra::Comm& comm, const std::string& what, bool show_output,
                       const std::function<void()>& step) {
  network::Failure mine;
  std::ostringstream held;
  std::streambuf* const out = std::cout.rdbuf(held.rdbuf());
  try {
    step();
  } catch (const Teuchos::Exceptions::InvalidParameter& e) {
    mine = {network::FailureKind::input, "solver parameters: " + what + ": " + parameter_error_summary(e.what()), comm.getRank()};
  } catch (const std::invalid_argument& e) {  // Belos's factory: no solver of that name
    mine = {network::FailureKind::input, "solver parameters: " + what + ": " + parameter_error_summary(e.what()), comm.getRank()};
  } catch (const Belos::BelosError& e) {
    mine = {network::FailureKind::numerical, what + ": " + e.what(), comm.getRank()};
  } catch (...) {
    mine = network::describe_failure(std::current_exception(), comm.getRank());
  }
  std::cout.rdbuf(out);
  if (!mine && show_output) std::cout << held.str();
  const network::Failure agreed = network::agree_on_failure(detail::raw_communicator(comm), mine);
  if (agreed) network::throw_failure(agreed);
}

void prepare_muelu_list(Teuchos::ParameterList& muelu, const RigidBodyModes& modes, const tpetra::CrsMatrix& matrix) {
  Teuchos::ParameterList& user = muelu.sublist("user data");
  user.set("Nullspace", modes.null_space);
  user.set("Coordinates", modes.coordinates);
  // MueLu never moves level 0 to fewer ranks: a system small enough to be its own coarsest
  // level would be factored distributed, which Amesos2 KLU2 gets wrong. On several ranks it
  // is coarsened once, so that the coarsest is a level that is gathered onto one rank.
  const auto rows = static_cast<int>(matrix.getGlobalNumRows());
  if (matrix.getComm()->getSize() > 1 && rows <= muelu.get<int>("coarse: max size")) muelu.set("coarse: max size", rows / 2);
}

}  // namespace detail

namespace {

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
    if (parameters.get<bool>("Block Scaling")) {
      scaling_.emplace(*reduced_);
      const auto mine = static_cast<long long>(scaling_->indefinite_blocks());
      Teuchos::reduceAll<int, long long>(*k_tilde_->getComm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(indefinite_blocks_));
      scaling_->scale(*reduced_);
      scaling_->to_scaled_solution(*modes.null_space);
    }
    setup_seconds_ = std::chrono::duration<double>(Clock::now() - start).count();  // MueLu's own is inner_'s
    // The generic Belos driver with MueLu, given what MueLu cannot find itself.
    Teuchos::ParameterList iterative = parameters;
    iterative.set("Preconditioner", "muelu");
    detail::prepare_muelu_list(iterative.sublist("MueLu"), modes, *reduced_);
    // MueLu's own output when asked for (its "verbosity"), else none.
    const Teuchos::ParameterList& muelu = parameters.sublist("MueLu");
    const bool verbose = muelu.isParameter("verbosity") && muelu.get<std::string>("verbosity") != "none";
    detail::agreed_collective(*k_tilde_->getComm(), "Multigrid (MueLu set-up)", verbose,
                      [&] { inner_ = make_iterative_solver(reduced_, iterative); });
  }

  SolveReport solve(const tpetra::MultiVector& b, tpetra::MultiVector& x) override {
    tpetra::MultiVector reduced_b(b, Teuchos::Copy);
    reduction_.to_reduced(reduced_b);
    if (scaling_) scaling_->to_scaled_rhs(reduced_b);
    SolveReport report;
    detail::agreed_collective(*k_tilde_->getComm(), "Multigrid (Belos " + belos_solver_ + ")", true,
                      [&] { report = inner_->solve(reduced_b, x); });
    if (scaling_) scaling_->from_scaled(x);
    reduction_.from_reduced(x);
    report.name = "multigrid:" + report.name.substr(report.name.find(':') + 1) + ", " +
                  std::to_string(reduction_.removed_modes()) + " structural modes removed";
    if (indefinite_blocks_ > 0) report.name += ", " + std::to_string(indefinite_blocks_) + " grain blocks not definite";
    report.setup_seconds += setup_seconds_;
    report.residual = relative_residual(*k_tilde_, x, b);  // of the answer, on the original system
    return report;
  }

private:
  Teuchos::RCP<const tpetra::CrsMatrix> k_tilde_;
  detail::StructuralReduction reduction_;
  Teuchos::RCP<tpetra::CrsMatrix> reduced_;
  std::optional<detail::BlockScaling> scaling_;
  long long indefinite_blocks_ = 0;  ///< over all ranks: grains scaled by their diagonal only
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
