// Direct solution of K~ X = B: K~ is regularised as K~ + alpha diag(K~), factored once, and the
// factorization is used in iterative refinement on the exact K~ until the residual reaches the
// requested tolerance. The regularisation makes the factorization exist when K~ has floppy
// modes; the refinement removes its effect on the solution (on the range of K~, each step
// multiplies the error by alpha d / (lambda + alpha d) per mode). CHOLMOD, KLU2 and Tacho factor
// on rank 0 the matrix gathered there; MUMPS factors it where it is, over every rank.
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include "granet/core/error.hpp"
#include "granet/core/test_failure.hpp"
#include "granet/solvers/linear_solver.hpp"
#include "granet/network/rank_agreement.hpp"
#include "mumps_factorization.hpp"
#include "root_gather.hpp"
#include "serial_factorization.hpp"
#include "solver_internals.hpp"

namespace granet::solvers {
namespace {

using granet::tpetra::CrsMatrix;
using granet::tpetra::MultiVector;
using GO = granet::tpetra::GlobalOrdinal;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// D of the regularisation K~ + alpha D, for this rank's rows of `a`: diag(K~), except that a
/// zero diagonal entry (a rotation that deforms no contact, as the spin of a two-coordinated
/// grain about its chord) takes the mean diagonal of its DOF component over all rows. Collective
/// (a rank without rows, as the non-root ranks of a gathered matrix, takes part with none).
std::vector<double> regularisation_diagonal(const CrsMatrix& a) {
  const auto row_map = a.getRowMap();
  const std::size_t n = row_map->getNodeNumElements();
  std::vector<double> diagonal;
  double sums[12] = {};  // per component: sum of the positive diagonal entries, then their count
  // This rank's part may fail alone (memory for the whole matrix's diagonal on rank 0).
  network::agreed_step(detail::raw_communicator(*a.getComm()), [&] {
    const auto matrix = a.getLocalMatrixHost();
    const auto col_map = a.getColMap();
    diagonal.assign(n, 0.0);
    for (std::size_t r = 0; r < n; ++r) {
      const GO row = row_map->getGlobalElement(static_cast<int>(r));
      for (auto k = matrix.graph.row_map(r); k < matrix.graph.row_map(r + 1); ++k)
        if (col_map->getGlobalElement(matrix.graph.entries(k)) == row) diagonal[r] = matrix.values(k);
      if (diagonal[r] > 0.0) {
        sums[row % 6] += diagonal[r];
        sums[6 + row % 6] += 1.0;
      }
    }
  });
  double total[12];
  Teuchos::reduceAll<int, double>(*a.getComm(), Teuchos::REDUCE_SUM, 12, sums, total);
  for (std::size_t r = 0; r < n; ++r) {
    const GO component = row_map->getGlobalElement(static_cast<int>(r)) % 6;
    if (!(diagonal[r] > 0.0) && total[6 + component] > 0.0) diagonal[r] = total[component] / total[6 + component];
  }
  return diagonal;
}

/// Calls `entry(local_row, row, column, value)` for each entry of the lower triangle (column <=
/// row, global indices) of this rank's rows of K~ + alpha D, row by row in the local order and,
/// within a row, by increasing column; a missing diagonal entry is alpha D alone.
template <typename Entry>
void for_each_regularised_lower_entry(const CrsMatrix& a, double alpha, const std::vector<double>& diagonal,
                                      Entry&& entry) {
  const auto matrix = a.getLocalMatrixHost();
  const auto row_map = a.getRowMap();
  const auto col_map = a.getColMap();
  std::vector<std::pair<GO, double>> row_entries;
  for (std::size_t r = 0; r < diagonal.size(); ++r) {
    const GO row = row_map->getGlobalElement(static_cast<int>(r));
    row_entries.clear();
    bool has_diagonal = false;
    for (auto k = matrix.graph.row_map(r); k < matrix.graph.row_map(r + 1); ++k) {
      const GO column = col_map->getGlobalElement(matrix.graph.entries(k));
      if (column > row) continue;
      has_diagonal = has_diagonal || column == row;
      row_entries.emplace_back(column, column == row ? matrix.values(k) + alpha * diagonal[r] : matrix.values(k));
    }
    if (!has_diagonal) row_entries.emplace_back(row, alpha * diagonal[r]);
    std::sort(row_entries.begin(), row_entries.end());
    for (const auto& [column, value] : row_entries) entry(r, row, column, value);
  }
}

/// The gathered matrix on rank 0 as the CSR of its lower triangle (row r holds the columns
/// c <= r; the root map numbers its rows 0 ... n-1 in order, root_gather.hpp).
detail::CsrMatrix lower_triangle_csr(const CrsMatrix& whole, double alpha, const std::vector<double>& diagonal) {
  detail::CsrMatrix csr;
  const long long n = static_cast<long long>(diagonal.size());
  csr.n = n;
  csr.row_start.assign(n + 1, 0);
  csr.column.reserve(whole.getNodeNumEntries() / 2 + n);
  csr.value.reserve(whole.getNodeNumEntries() / 2 + n);
  for_each_regularised_lower_entry(whole, alpha, diagonal, [&](std::size_t local, GO, GO column, double value) {
    csr.column.push_back(column);
    csr.value.push_back(value);
    csr.row_start[local + 1] = static_cast<long long>(csr.column.size());
  });
  return csr;
}

/// This rank's rows of K~ + alpha D, lower triangle, as MUMPS takes them (1-based, 32-bit
/// indices): nothing is gathered.
detail::DistributedTriangle distributed_lower_triangle(const CrsMatrix& a, double alpha,
                                                       const std::vector<double>& diagonal) {
  const auto order = a.getRowMap()->getGlobalNumElements();
  GRANET_REQUIRE(order <= static_cast<Tpetra::global_size_t>(std::numeric_limits<int>::max()),
                 "MUMPS: the order " + std::to_string(order) + " does not fit MUMPS's 32-bit indices");
  detail::DistributedTriangle entries;
  entries.n = static_cast<int>(order);
  const std::size_t expected = a.getNodeNumEntries() / 2 + diagonal.size();
  entries.row.reserve(expected);
  entries.column.reserve(expected);
  entries.value.reserve(expected);
  for_each_regularised_lower_entry(a, alpha, diagonal, [&](std::size_t, GO row, GO column, double value) {
    entries.row.push_back(static_cast<int>(row + 1));
    entries.column.push_back(static_cast<int>(column + 1));
    entries.value.push_back(value);
  });
  return entries;
}

std::string megabytes(double mb) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MB", mb);
  return text;
}

class DirectSolver final : public LinearSolver {
public:
  DirectSolver(const Teuchos::RCP<const CrsMatrix>& matrix, const Teuchos::ParameterList& parameters)
      : matrix_(matrix), gather_(matrix->getRowMap()) {
    const auto start = Clock::now();
    kind_ = parameters.get<std::string>("Factorization");
    alpha_ = parameters.get<double>("Regularization");
    tolerance_ = parameters.get<double>("Refinement Tolerance");
    max_steps_ = parameters.get<int>("Maximum Refinement Steps");
    const auto comm = matrix->getComm();
    if (kind_ == "mumps") {
      factor_distributed(parameters.sublist("MUMPS"));
    } else {
      const Teuchos::RCP<const CrsMatrix> whole = gather_.matrix(*matrix);
      const std::vector<double> diagonal = regularisation_diagonal(*whole);
      // Factor on rank 0; a failure there (the factorization, or memory for the copy) must
      // stop every rank, not leave them waiting.
      detail::on_root(*comm, [&] {
        inject_test_failure("factorize");
        const detail::CsrMatrix csr = lower_triangle_csr(*whole, alpha_, diagonal);
        try {
          factorization_ = detail::factorize(kind_, csr);
        } catch (const NumericalError& e) {
          throw NumericalError("direct solver (" + kind_ + "): " + e.what());
        }
      });
    }
    setup_seconds_ = seconds_since(start);
  }

  SolveReport solve(const MultiVector& b, MultiVector& x) override {
    const auto start = Clock::now();
    const int n_rhs = static_cast<int>(b.getNumVectors());
    MultiVector residual(b, Teuchos::Copy), correction(b.getMap(), n_rhs);
    MultiVector root_residual(gather_.root_map(), n_rhs), root_correction(gather_.root_map(), n_rhs);
    x.putScalar(0.0);
    SolveReport report;
    report.name = name_.empty() ? "direct:" + kind_ : name_;
    report.setup_seconds = setup_seconds_;
    for (int step = 1; step <= max_steps_; ++step) {
      gather_.to_root(residual, root_residual);
      solve_on_root(root_residual, root_correction);
      gather_.from_root(root_correction, correction);
      x.update(1.0, correction, 1.0);
      matrix_->apply(x, residual);
      residual.update(1.0, b, -1.0);  // residual = b - K x
      report.iterations = step;
      report.residual = detail::residual_ratio(residual, b);
      if (report.residual <= tolerance_) break;
    }
    report.solve_seconds = seconds_since(start);
    return report;
  }

private:
  /// MUMPS on every rank, from each rank's own rows. Its failures are every rank's already
  /// (INFOG is global); what happens on one rank only (the injected failure, memory for the
  /// entries) is agreed before MUMPS's first collective call.
  void factor_distributed(const Teuchos::ParameterList& mumps) {
    const MPI_Comm comm = detail::raw_communicator(*matrix_->getComm());
    detail::MumpsOptions options;
    options.ordering = mumps.get<std::string>("Ordering");
    options.workspace_increase = mumps.get<int>("Workspace Increase");
    options.low_rank_tolerance = mumps.get<double>("Low Rank Tolerance");
    options.positive_definite = mumps.get<bool>("Positive Definite");
    detail::check_mumps_options(options);
    // MUMPS's host holds the right-hand sides in the global numbering, which must be the root
    // map's local one.
    const auto root = gather_.root_map();
    detail::on_root(*matrix_->getComm(), [&] {
      bool in_order = true;
      for (std::size_t k = 0; k < root->getNodeNumElements(); ++k)
        in_order = in_order && root->getGlobalElement(static_cast<int>(k)) == static_cast<GO>(k);
      GRANET_ASSERT(in_order, "direct solver (mumps): the rows on rank 0 are not numbered 0 ... n-1 in order");
    });
    const std::vector<double> diagonal = regularisation_diagonal(*matrix_);
    detail::DistributedTriangle entries;
    network::agreed_step(comm, [&] {
      inject_test_failure("factorize");
      entries = distributed_lower_triangle(*matrix_, alpha_, diagonal);
    });
    try {
      mumps_ = std::make_unique<detail::MumpsFactorization>(comm, std::move(entries), options);
    } catch (const NumericalError& e) {
      throw NumericalError(std::string("direct solver (mumps): ") + e.what());
    }
    const detail::MumpsStatistics& stats = mumps_->statistics();
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, "%.3g entries in the factors, %.2g operations", stats.factor_entries,
                  stats.operations);
    name_ = "direct:mumps (" + stats.ordering + " ordering, " + numbers + ", peak " +
            megabytes(stats.peak_megabytes_per_rank) + " a rank" +
            (options.low_rank_tolerance > 0 ? ", low rank" : "") + ")";
  }

  /// root_correction = (K~ + alpha D)^-1 root_residual, both on rank 0. Collective; what rank 0
  /// does alone (its buffers, the serial factorization's solve) is agreed.
  void solve_on_root(const MultiVector& root_residual, MultiVector& root_correction) {
    const std::size_t n = gather_.root_map()->getNodeNumElements();
    const int n_rhs = static_cast<int>(root_residual.getNumVectors());
    std::vector<double> rhs, solution;
    auto to_columns = [&] {
      rhs.resize(n * n_rhs);
      auto view = root_residual.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (int j = 0; j < n_rhs; ++j)
        for (std::size_t i = 0; i < n; ++i) rhs[j * n + i] = view(i, j);
    };
    auto from_columns = [&](const std::vector<double>& x) {
      auto view = root_correction.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (int j = 0; j < n_rhs; ++j)
        for (std::size_t i = 0; i < n; ++i) view(i, j) = x[j * n + i];
    };
    const tpetra::Comm& comm = *matrix_->getComm();
    if (mumps_) {
      detail::on_root(comm, to_columns);
      try {
        mumps_->solve(n_rhs, rhs.data());  // in place: rhs becomes the solution
      } catch (const NumericalError& e) {
        throw NumericalError(std::string("direct solver (mumps): ") + e.what());
      }
      detail::on_root(comm, [&] { from_columns(rhs); });
    } else {
      detail::on_root(comm, [&] {
        to_columns();
        solution.resize(n * n_rhs);
        factorization_->solve(n_rhs, rhs.data(), solution.data());
        from_columns(solution);
      });
    }
  }

  Teuchos::RCP<const CrsMatrix> matrix_;
  detail::RootGather gather_;
  std::unique_ptr<detail::SerialFactorization> factorization_;  ///< on rank 0 (cholmod, klu2, tacho)
  std::unique_ptr<detail::MumpsFactorization> mumps_;           ///< on every rank
  std::string kind_, name_;
  double alpha_ = 0.0, tolerance_ = 0.0, setup_seconds_ = 0.0;
  int max_steps_ = 0;
};

}  // namespace

std::unique_ptr<LinearSolver> make_direct_solver(const Teuchos::RCP<const CrsMatrix>& matrix,
                                                 const Teuchos::ParameterList& parameters) {
  return std::make_unique<DirectSolver>(matrix, parameters);
}

}  // namespace granet::solvers
