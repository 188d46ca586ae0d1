// Direct solution of K~ X = B: K~ is gathered onto rank 0, regularised as K~ + alpha diag(K~),
// factored once, and the factorization is used in iterative refinement on the exact K~ until
// the residual reaches the requested tolerance. The regularisation makes the factorization
// exist when K~ has floppy modes; the refinement removes its effect on the solution (on the
// range of K~, each step multiplies the error by alpha d / (lambda + alpha d) per mode).
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <chrono>

#include "granet/core/error.hpp"
#include "granet/solvers/linear_solver.hpp"
#include "serial_factorization.hpp"
#include "solver_internals.hpp"

namespace granet::solvers {
namespace {

using granet::tpetra::CrsMatrix;
using granet::tpetra::Map;
using granet::tpetra::MultiVector;
using GO = granet::tpetra::GlobalOrdinal;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// K~ on rank 0 as CSR, both triangles, plus alpha D on the diagonal: D = diag(K~), except
/// that a zero diagonal entry (a rotation that deforms no contact, as the spin of a
/// two-coordinated grain about its chord) takes the mean diagonal of its DOF component.
detail::CsrMatrix gather_to_root(const CrsMatrix& a, const Tpetra::Import<>& importer,
                                 const Teuchos::RCP<const Map>& root_map, double alpha) {
  CrsMatrix root(root_map, 0);
  root.doImport(a, importer, Tpetra::INSERT);
  root.fillComplete(a.getDomainMap(), a.getRangeMap());
  detail::CsrMatrix csr;
  if (a.getComm()->getRank() != 0) return csr;
  const auto col_map = root.getColMap();
  csr.n = static_cast<long long>(root_map->getNodeNumElements());
  csr.row_start.assign(csr.n + 1, 0);
  std::vector<double> diagonal(csr.n, 0.0);
  double component_sum[6] = {}, component_count[6] = {};
  for (long long r = 0; r < csr.n; ++r) {
    CrsMatrix::local_inds_host_view_type indices;
    CrsMatrix::values_host_view_type values;
    root.getLocalRowView(static_cast<int>(r), indices, values);
    for (std::size_t k = 0; k < indices.extent(0); ++k)
      if (col_map->getGlobalElement(indices(k)) == r) diagonal[r] = values(k);
    if (diagonal[r] > 0.0) {
      component_sum[r % 6] += diagonal[r];
      component_count[r % 6] += 1.0;
    }
  }
  for (long long r = 0; r < csr.n; ++r)
    if (!(diagonal[r] > 0.0) && component_count[r % 6] > 0.0) diagonal[r] = component_sum[r % 6] / component_count[r % 6];
  for (long long r = 0; r < csr.n; ++r) {
    CrsMatrix::local_inds_host_view_type indices;
    CrsMatrix::values_host_view_type values;
    root.getLocalRowView(static_cast<int>(r), indices, values);
    std::vector<std::pair<long long, double>> row;
    bool has_diagonal = false;
    for (std::size_t k = 0; k < indices.extent(0); ++k) {
      const long long column = col_map->getGlobalElement(indices(k));
      has_diagonal = has_diagonal || column == r;
      row.emplace_back(column, column == r ? values(k) + alpha * diagonal[r] : values(k));
    }
    if (!has_diagonal) row.emplace_back(r, alpha * diagonal[r]);
    std::sort(row.begin(), row.end());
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
      : matrix_(matrix) {
    const auto start = Clock::now();
    kind_ = parameters.get<std::string>("Factorization");
    alpha_ = parameters.get<double>("Regularization");
    tolerance_ = parameters.get<double>("Refinement Tolerance");
    max_steps_ = parameters.get<int>("Maximum Refinement Steps");
    const auto comm = matrix->getComm();
    const auto n = matrix->getRowMap()->getGlobalNumElements();
    root_map_ = Teuchos::rcp(new Map(n, comm->getRank() == 0 ? n : 0, GO(0), comm));
    importer_ = Teuchos::rcp(new Tpetra::Import<>(matrix->getRowMap(), root_map_));
    const detail::CsrMatrix csr = gather_to_root(*matrix, *importer_, root_map_, alpha_);
    // Factor on rank 0; a failure there must stop every rank, not leave them waiting.
    std::string failure;
    if (comm->getRank() == 0) {
      try {
        factorization_ = detail::factorize(kind_, csr);
      } catch (const std::exception& e) {
        failure = e.what();
      }
    }
    int failed = failure.empty() ? 0 : 1;
    Teuchos::broadcast(*comm, 0, &failed);
    if (failed) throw NumericalError("direct solver (" + kind_ + "): " + (failure.empty() ? "failed on rank 0" : failure));
    setup_seconds_ = seconds_since(start);
  }

  SolveReport solve(const MultiVector& b, MultiVector& x) override {
    const auto start = Clock::now();
    const int n_rhs = static_cast<int>(b.getNumVectors());
    MultiVector residual(b, Teuchos::Copy), correction(b.getMap(), n_rhs);
    MultiVector root_residual(root_map_, n_rhs), root_correction(root_map_, n_rhs);
    x.putScalar(0.0);
    SolveReport report;
    report.name = "direct:" + kind_;
    report.setup_seconds = setup_seconds_;
    for (int step = 1; step <= max_steps_; ++step) {
      root_residual.doImport(residual, *importer_, Tpetra::INSERT);
      if (matrix_->getComm()->getRank() == 0) {
        const std::size_t n = root_map_->getNodeNumElements();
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
      }
      correction.doExport(root_correction, *importer_, Tpetra::INSERT);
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
  Teuchos::RCP<const Map> root_map_;
  Teuchos::RCP<Tpetra::Import<>> importer_;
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
