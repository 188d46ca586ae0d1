// Direct solution of K~ X = B: K~ is gathered onto rank 0, regularised as K~ + alpha diag(K~),
// factored once, and the factorization is used in iterative refinement on the exact K~ until
// the residual reaches the requested tolerance. The regularisation makes the factorization
// exist when K~ has floppy modes; the refinement removes its effect on the solution (on the
// range of K~, each step multiplies the error by alpha d / (lambda + alpha d) per mode).
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <chrono>

#include "granet/core/error.hpp"
#include "granet/core/test_failure.hpp"
#include "granet/solvers/linear_solver.hpp"
#include "root_gather.hpp"
#include "serial_factorization.hpp"
#include "solver_internals.hpp"

namespace granet::solvers {
namespace {

using granet::tpetra::CrsMatrix;
using granet::tpetra::MultiVector;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The upper triangle of K~ + alpha D as CSR (row r holds the columns c <= r), on rank 0:
/// D = diag(K~), except that a zero diagonal entry (a rotation that deforms no contact, as the
/// spin of a two-coordinated grain about its chord) takes the mean diagonal of its DOF component.
/// `local`: the whole matrix, on rank 0 (gathered there unless on one rank).
detail::CsrMatrix upper_triangle(const CrsMatrix& local, double alpha) {
  detail::CsrMatrix csr;
  const auto matrix = local.getLocalMatrixHost();
  const auto col_map = local.getColMap();
  const long long n = static_cast<long long>(local.getRowMap()->getNodeNumElements());
  std::vector<long long> global_column(col_map->getNodeNumElements());
  for (std::size_t k = 0; k < global_column.size(); ++k) global_column[k] = col_map->getGlobalElement(static_cast<int>(k));
  const bool sorted = std::is_sorted(global_column.begin(), global_column.end());
  std::vector<double> diagonal(n, 0.0);
  double component_sum[6] = {}, component_count[6] = {};
  for (long long r = 0; r < n; ++r) {
    for (auto k = matrix.graph.row_map(r); k < matrix.graph.row_map(r + 1); ++k)
      if (global_column[matrix.graph.entries(k)] == r) diagonal[r] = matrix.values(k);
    if (diagonal[r] > 0.0) {
      component_sum[r % 6] += diagonal[r];
      component_count[r % 6] += 1.0;
    }
  }
  for (long long r = 0; r < n; ++r)
    if (!(diagonal[r] > 0.0) && component_count[r % 6] > 0.0) diagonal[r] = component_sum[r % 6] / component_count[r % 6];
  csr.n = n;
  csr.row_start.assign(n + 1, 0);
  csr.column.reserve(matrix.values.extent(0) / 2 + n);
  csr.value.reserve(matrix.values.extent(0) / 2 + n);
  std::vector<std::pair<long long, double>> row;
  for (long long r = 0; r < n; ++r) {
    row.clear();
    bool has_diagonal = false;
    for (auto k = matrix.graph.row_map(r); k < matrix.graph.row_map(r + 1); ++k) {
      const long long column = global_column[matrix.graph.entries(k)];
      if (column > r) continue;
      has_diagonal = has_diagonal || column == r;
      row.emplace_back(column, column == r ? matrix.values(k) + alpha * diagonal[r] : matrix.values(k));
    }
    if (!has_diagonal) row.emplace_back(r, alpha * diagonal[r]);
    if (!sorted || !has_diagonal) std::sort(row.begin(), row.end());
    for (const auto& [column, value] : row) {
      csr.column.push_back(column);
      csr.value.push_back(value);
    }
    csr.row_start[r + 1] = static_cast<long long>(csr.column.size());
  }
  return csr;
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
    const Teuchos::RCP<const CrsMatrix> whole = gather_.matrix(*matrix);
    // Factor on rank 0; a failure there (the factorization, or memory for the copy) must stop
    // every rank, not leave them waiting.
    detail::on_root(*comm, [&] {
      inject_test_failure("factorize");
      const detail::CsrMatrix csr = upper_triangle(*whole, alpha_);
      try {
        factorization_ = detail::factorize(kind_, csr);
      } catch (const NumericalError& e) {
        throw NumericalError("direct solver (" + kind_ + "): " + e.what());
      }
    });
    setup_seconds_ = seconds_since(start);
  }

  SolveReport solve(const MultiVector& b, MultiVector& x) override {
    const auto start = Clock::now();
    const int n_rhs = static_cast<int>(b.getNumVectors());
    MultiVector residual(b, Teuchos::Copy), correction(b.getMap(), n_rhs);
    MultiVector root_residual(gather_.root_map(), n_rhs), root_correction(gather_.root_map(), n_rhs);
    x.putScalar(0.0);
    SolveReport report;
    report.name = "direct:" + kind_;
    report.setup_seconds = setup_seconds_;
    for (int step = 1; step <= max_steps_; ++step) {
      gather_.to_root(residual, root_residual);
      detail::on_root(*matrix_->getComm(), [&] {
        const std::size_t n = gather_.root_map()->getNodeNumElements();
        std::vector<double> rhs(n * n_rhs), solution(n * n_rhs);
        {
          auto view = root_residual.getLocalViewHost(Tpetra::Access::ReadOnly);
          for (int j = 0; j < n_rhs; ++j)
            for (std::size_t i = 0; i < n; ++i) rhs[j * n + i] = view(i, j);
        }
        factorization_->solve(n_rhs, rhs.data(), solution.data());
        auto view = root_correction.getLocalViewHost(Tpetra::Access::OverwriteAll);
        for (int j = 0; j < n_rhs; ++j)
          for (std::size_t i = 0; i < n; ++i) view(i, j) = solution[j * n + i];
      });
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
  Teuchos::RCP<const CrsMatrix> matrix_;
  detail::RootGather gather_;
  std::unique_ptr<detail::SerialFactorization> factorization_;
  std::string kind_;
  double alpha_ = 0.0, tolerance_ = 0.0, setup_seconds_ = 0.0;
  int max_steps_ = 0;
};

}  // namespace

std::unique_ptr<LinearSolver> make_direct_solver(const Teuchos::RCP<const CrsMatrix>& matrix,
                                                 const Teuchos::ParameterList& parameters) {
  return std::make_unique<DirectSolver>(matrix, parameters);
}

}  // namespace granet::solvers
