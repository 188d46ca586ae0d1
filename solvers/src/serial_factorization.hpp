#pragma once
// A sparse symmetric matrix factored on one process, used by the direct solver after it has
// gathered K~ onto rank 0. Trilinos-free interface; back ends: CHOLMOD, and Amesos2's KLU2 or
// Tacho run on a one-process communicator.
#include <memory>
#include <string>
#include <vector>

namespace granet::solvers::detail {

/// Compressed sparse rows of the upper triangle of a symmetric matrix: row r holds the
/// columns c <= r, sorted (equivalently, the lower triangle in compressed columns).
struct CsrMatrix {
  long long n = 0;
  std::vector<long long> row_start;  ///< n + 1 entries
  std::vector<long long> column;
  std::vector<double> value;
};

class SerialFactorization {
public:
  virtual ~SerialFactorization() = default;
  /// Solves A X = B for `n_rhs` column-major right-hand sides of length n.
  virtual void solve(int n_rhs, const double* b, double* x) = 0;
};

/// `kind`: "cholmod", "klu2", "tacho". Throws NumericalError if the factorization fails, e.g.
/// (CHOLMOD) a matrix that is not positive definite.
std::unique_ptr<SerialFactorization> factorize(const std::string& kind, const CsrMatrix& matrix);

std::unique_ptr<SerialFactorization> factorize_cholmod(const CsrMatrix& matrix);
std::unique_ptr<SerialFactorization> factorize_amesos2(const std::string& solver, const CsrMatrix& matrix);

}  // namespace granet::solvers::detail
