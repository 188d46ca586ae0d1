// Anasazi on a shift-and-invert operator P (A - sigma I)^-1 P, applied by granet's direct solver
// (factored once on rank 0, one solve per application), P the projector off the structural kernel;
// and what the preconditioned LOBPCG (preconditioned_lobpcg.cpp) shares with it: the shifted
// copy, the initial block, the convergence check.
#include <AnasaziBasicEigenproblem.hpp>
#include <AnasaziBlockDavidsonSolMgr.hpp>
#include <AnasaziBlockKrylovSchurSolMgr.hpp>
#include <AnasaziLOBPCGSolMgr.hpp>
#include <AnasaziTpetraAdapter.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Operator.hpp>

#include <chrono>
#include <cmath>

#include "eigen_internals.hpp"
#include "granet/core/error.hpp"
#include "granet/solvers/linear_solver.hpp"

namespace granet::solvers::detail {
namespace {

using MV = tpetra::MultiVector;
using OP = Tpetra::Operator<double>;

/// Y = alpha P (A - sigma I)^-1 P X + beta Y, P the projector off a known invariant subspace (the
/// structural kernel): applied once per application instead of the eigensolver's repeated
/// orthogonalisation of every basis vector against that subspace.
class ShiftInvertOperator final : public OP {
public:
  ShiftInvertOperator(const Teuchos::RCP<const tpetra::CrsMatrix>& shifted, bool definite,
                      const std::string& factorization, Projection projection, long long deflated_dimension,
                      OperatorStatistics& statistics)
      : shifted_(shifted), projection_(std::move(projection)), deflated_dimension_(deflated_dimension),
        statistics_(statistics) {
    const auto start = std::chrono::steady_clock::now();
    Teuchos::ParameterList p;
    p.set("Solver", "direct");
    Teuchos::ParameterList& direct = p.sublist("Direct");
    if (factorization == "mumps") {
      direct.set("Factorization", "mumps");
      direct.sublist("MUMPS").set("Positive Definite", definite);
    } else {
      GRANET_ASSERT(factorization == "cholmod", "shift-and-invert: unknown factorization '" + factorization + "'");
      direct.set("Factorization", definite ? "cholmod" : "klu2");
    }
    direct.set("Regularization", 0.0);
    // One solve with the factors, no refinement: the operator is then a fixed linear map, the
    // exact inverse of a matrix within rounding of A - sigma I, whose eigenvectors are those of
    // A to ~ cond * eps. The Rayleigh quotients on A itself, computed afterwards, are accurate
    // to the square of that, and every returned pair's residual on A is checked.
    direct.set("Refinement Tolerance", 0.0);
    direct.set("Maximum Refinement Steps", 1);
    solver_ = make_linear_solver(shifted, p);
    statistics_.setup_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  Teuchos::RCP<const Tpetra::Map<>> getDomainMap() const override { return shifted_->getRowMap(); }
  Teuchos::RCP<const Tpetra::Map<>> getRangeMap() const override { return shifted_->getRowMap(); }
  void apply(const MV& x, MV& y, Teuchos::ETransp, double alpha, double beta) const override {
    const auto start = std::chrono::steady_clock::now();
    MV projected(x, Teuchos::Copy), solution(x.getMap(), x.getNumVectors());
    project(projected);
    const SolveReport report = solver_->solve(projected, solution);
    project(solution);
    statistics_.applications += static_cast<long long>(x.getNumVectors());
    statistics_.refinement_steps += report.iterations;
    statistics_.solver = report.name;
    statistics_.apply_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // A factorization that is not an inverse within rounding (a singular shifted matrix) shows
    // here, long before the eigensolver would notice.
    if (!(report.residual <= 1e-4))
      throw NumericalError("shift-and-invert: a solve ended with relative residual " + std::to_string(report.residual) +
                           " (the shift is too close to an eigenvalue)");
    y.update(alpha, solution, beta);
  }

  long long deflated_dimension() const { return deflated_dimension_; }
  void project(MV& v) const {
    if (projection_) projection_(v);
  }

private:
  Teuchos::RCP<const tpetra::CrsMatrix> shifted_;
  Projection projection_;
  long long deflated_dimension_ = 0;
  std::unique_ptr<LinearSolver> solver_;
  OperatorStatistics& statistics_;
};

template <class Manager>
Anasazi::ReturnType run(const Teuchos::RCP<Anasazi::BasicEigenproblem<double, MV, OP>>& problem,
                        Teuchos::ParameterList& parameters) {
  Manager manager(problem, parameters);
  return manager.solve();
}

}  // namespace

double hashed_uniform(long long row, int column, unsigned seed) {
  // splitmix64 of (row, column, seed)
  unsigned long long z = static_cast<unsigned long long>(row) * 0x9E3779B97F4A7C15ull +
                         static_cast<unsigned long long>(column) * 0xBF58476D1CE4E5B9ull + seed * 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5;
}

Teuchos::RCP<tpetra::CrsMatrix> shifted_copy(const tpetra::CrsMatrix& a, double shift) {
  auto b = Teuchos::rcp(new tpetra::CrsMatrix(a, Teuchos::Copy));
  b->resumeFill();
  const auto rows = a.getRowMap();
  for (std::size_t r = 0; r < rows->getNodeNumElements(); ++r) {
    const auto global = rows->getGlobalElement(static_cast<int>(r));
    const auto summed = b->sumIntoGlobalValues(global, Teuchos::tuple<tpetra::GlobalOrdinal>(global),
                                               Teuchos::tuple<double>(-shift));
    GRANET_ASSERT(summed == 1, "shift-and-invert: row " + std::to_string(global) + " has no diagonal entry");
  }
  b->fillComplete(a.getDomainMap(), a.getRangeMap());
  return b;
}

Teuchos::RCP<MV> initial_block(const Teuchos::RCP<const tpetra::Map>& map, int block) {
  auto initial = Teuchos::rcp(new MV(map, static_cast<std::size_t>(block)));
  auto view = initial->getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (std::size_t r = 0; r < map->getNodeNumElements(); ++r)
    for (int j = 0; j < block; ++j) view(r, j) = hashed_uniform(map->getGlobalElement(static_cast<int>(r)), j, 7u);
  return initial;
}

void require_converged(bool converged, int found, const EigenRequest& request, const std::string& advice) {
  if (!converged || found < request.nev)
    throw NumericalError("Anasazi " + eigen_method_name(request.method) + ": " + std::to_string(found) + " of " +
                         std::to_string(request.nev) + " eigenpairs converged (" + advice + ")");
}

class ShiftInvert {
public:
  Teuchos::RCP<ShiftInvertOperator> op;
};

std::shared_ptr<ShiftInvert> make_shift_invert(const Teuchos::RCP<const tpetra::CrsMatrix>& a, double shift, bool definite,
                                               const std::string& factorization, Projection projection,
                                               long long deflated_dimension, OperatorStatistics& statistics) {
  auto out = std::make_shared<ShiftInvert>();
  out->op = Teuchos::rcp(new ShiftInvertOperator(shifted_copy(*a, shift), definite, factorization,
                                                 std::move(projection), deflated_dimension, statistics));
  return out;
}

Teuchos::RCP<MV> shift_invert_vectors(const std::shared_ptr<ShiftInvert>& shift_invert, const Teuchos::RCP<const MV>& aux,
                                      const EigenRequest& request) {
  const Teuchos::RCP<OP> op = shift_invert->op;
  const auto a_map = op->getDomainMap();
  const int block = std::max(1, request.block_size);
  const Teuchos::RCP<MV> initial = initial_block(a_map, block);
  shift_invert->op->project(*initial);
  auto problem = Teuchos::rcp(new Anasazi::BasicEigenproblem<double, MV, OP>(op, initial));
  problem->setHermitian(true);
  problem->setNEV(request.nev);
  if (aux != Teuchos::null && aux->getNumVectors() > 0) problem->setAuxVecs(aux);
  GRANET_ASSERT(problem->setProblem(), "Anasazi: the eigenproblem could not be set up");

  Teuchos::ParameterList p;
  p.set("Verbosity", static_cast<int>(Anasazi::Errors));
  p.set("Convergence Tolerance", request.tolerance);
  p.set("Block Size", block);
  p.set("Maximum Restarts", request.max_restarts);
  // Enough room for the wanted vectors and a few blocks more, within the space the auxiliary
  // vectors leave (Anasazi refuses a basis that cannot be orthogonal).
  const long long dimension = static_cast<long long>(a_map->getGlobalNumElements()) - shift_invert->op->deflated_dimension() -
                              (aux == Teuchos::null ? 0 : static_cast<long long>(aux->getNumVectors()));
  const int blocks = static_cast<int>(std::min<long long>(std::max(3, (2 * request.nev + 10) / block + 2), (dimension - 1) / block));
  GRANET_REQUIRE(blocks >= 2 && static_cast<long long>(blocks) * block > request.nev + block,
                 "Anasazi: " + std::to_string(request.nev) + " modes do not fit in the " + std::to_string(dimension) +
                     " unknowns outside the structural kernel; use --method dense for so small a network");
  Anasazi::ReturnType status = Anasazi::Unconverged;
  switch (request.method) {
    case EigenMethod::lobpcg:
      p.set("Which", "LR");
      p.set("Use Locking", true);
      p.set("Max Locked", request.nev);
      p.set("Full Ortho", true);
      p.set("Maximum Iterations", request.max_iterations);
      status = run<Anasazi::LOBPCGSolMgr<double, MV, OP>>(problem, p);
      break;
    case EigenMethod::block_davidson:
      p.set("Which", "LR");
      p.set("Num Blocks", blocks);
      p.set("Use Locking", true);
      p.set("Max Locked", request.nev);
      status = run<Anasazi::BlockDavidsonSolMgr<double, MV, OP>>(problem, p);
      break;
    case EigenMethod::krylov_schur:
      p.set("Which", "LM");
      p.set("Num Blocks", blocks);
      status = run<Anasazi::BlockKrylovSchurSolMgr<double, MV, OP>>(problem, p);
      break;
    default:
      throw InternalError("Anasazi: not an Anasazi method: " + eigen_method_name(request.method));
  }
  const Anasazi::Eigensolution<double, MV>& solution = problem->getSolution();
  require_converged(status == Anasazi::Converged, solution.numVecs, request,
                    "try --method krylov-schur, a larger --max-restarts or a looser --tolerance");
  return solution.Evecs;
}

}  // namespace granet::solvers::detail
