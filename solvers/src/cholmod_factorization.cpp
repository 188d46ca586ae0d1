// CHOLMOD (SuiteSparse) supernodal Cholesky: the fastest direct factorization of K~ available
// here (it calls the optimised BLAS for its dense supernodes).
#include <suitesparse/cholmod.h>

#include <new>

#include "granet/core/error.hpp"
#include "granet/core/test_failure.hpp"
#include "serial_factorization.hpp"

namespace granet::solvers::detail {
namespace {

class CholmodFactorization final : public SerialFactorization {
public:
  explicit CholmodFactorization(const CsrMatrix& a) {
    cholmod_l_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.print = 0;
    // Row r of the CSR holds the columns c <= r; read as compressed columns, column r holds the
    // rows c <= r: the upper triangle, CHOLMOD's stype = 1.
    matrix_ = cholmod_l_allocate_sparse(a.n, a.n, a.value.size(), 1, 1, 1, CHOLMOD_REAL, &common_);
    if (!matrix_) fail("cannot allocate the matrix");
    auto* p = static_cast<SuiteSparse_long*>(matrix_->p);
    auto* i = static_cast<SuiteSparse_long*>(matrix_->i);
    auto* x = static_cast<double*>(matrix_->x);
    for (long long k = 0; k <= a.n; ++k) p[k] = a.row_start[k];
    for (std::size_t k = 0; k < a.value.size(); ++k) {
      i[k] = a.column[k];
      x[k] = a.value[k];
    }
    factor_ = cholmod_l_analyze(matrix_, &common_);
    if (!factor_) fail("the analysis (ordering) failed");
    cholmod_l_factorize(matrix_, factor_, &common_);
    if (common_.status != CHOLMOD_OK || factor_->minor < static_cast<std::size_t>(a.n)) {
      const long long column = static_cast<long long>(factor_->minor);
      release();
      throw NumericalError("CHOLMOD: the matrix is not positive definite (column " + std::to_string(column) + ")");
    }
  }
  ~CholmodFactorization() override { release(); }

  void solve(int n_rhs, const double* b, double* x) override {
    cholmod_dense* rhs = cholmod_l_allocate_dense(matrix_->nrow, n_rhs, matrix_->nrow, CHOLMOD_REAL, &common_);
    if (!rhs) throw_status("cannot allocate the right-hand sides", common_.status);
    std::copy(b, b + matrix_->nrow * n_rhs, static_cast<double*>(rhs->x));
    cholmod_dense* solution = cholmod_l_solve(CHOLMOD_A, factor_, rhs, &common_);
    try {
      inject_test_failure("solve");
    } catch (const NumericalError&) {
      cholmod_l_free_dense(&solution, &common_);  // as if CHOLMOD had returned NULL
    }
    if (!solution) {
      cholmod_l_free_dense(&rhs, &common_);
      throw_status("the solve returned no solution", common_.status);
    }
    const auto* values = static_cast<const double*>(solution->x);
    std::copy(values, values + matrix_->nrow * n_rhs, x);
    cholmod_l_free_dense(&solution, &common_);
    cholmod_l_free_dense(&rhs, &common_);
  }

private:
  /// CHOLMOD returns NULL when it fails (out of memory, an invalid matrix) and says why in its
  /// status; out of memory is std::bad_alloc, anything else a failed numerical step.
  [[noreturn]] static void throw_status(const std::string& what, int status) {
    if (status == CHOLMOD_OUT_OF_MEMORY) throw std::bad_alloc();
    throw NumericalError("CHOLMOD: " + what + " (status " + std::to_string(status) + ")");
  }
  /// In the constructor: releases what was made, then throws.
  [[noreturn]] void fail(const std::string& what) {
    const int status = common_.status;
    release();
    throw_status(what, status);
  }
  void release() {
    if (factor_) cholmod_l_free_factor(&factor_, &common_);
    if (matrix_) cholmod_l_free_sparse(&matrix_, &common_);
    if (started_) cholmod_l_finish(&common_);
    started_ = false;
  }
  cholmod_common common_{};
  cholmod_sparse* matrix_ = nullptr;
  cholmod_factor* factor_ = nullptr;
  bool started_ = true;
};

}  // namespace

std::unique_ptr<SerialFactorization> factorize_cholmod(const CsrMatrix& matrix) {
  return std::make_unique<CholmodFactorization>(matrix);
}

std::unique_ptr<SerialFactorization> factorize(const std::string& kind, const CsrMatrix& matrix) {
  if (kind == "cholmod") return factorize_cholmod(matrix);
  if (kind == "klu2") return factorize_amesos2("KLU2", matrix);
  if (kind == "tacho") return factorize_amesos2("Tacho", matrix);
  throw InputError("direct solver: unknown factorization '" + kind + "' (expected cholmod, klu2 or tacho)");
}

}  // namespace granet::solvers::detail
