// Amesos2 factorizations (KLU2, Tacho) of a matrix held by one process. They run on a
// one-process communicator: Amesos2 KLU2 on several ranks returned wrong solutions in Debian's
// Trilinos 13.2 (see docs/solvers.md), so granet gathers the matrix itself.
#include <Amesos2.hpp>
#include <Teuchos_DefaultSerialComm.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "granet/core/error.hpp"
#include "granet/network/tpetra_types.hpp"
#include "serial_factorization.hpp"

namespace granet::solvers::detail {
namespace {

using granet::tpetra::CrsMatrix;
using granet::tpetra::Map;
using granet::tpetra::MultiVector;
using GO = granet::tpetra::GlobalOrdinal;

class Amesos2Factorization final : public SerialFactorization {
public:
  Amesos2Factorization(const std::string& solver, const CsrMatrix& a) {
    const auto comm = Teuchos::rcp(new Teuchos::SerialComm<int>());
    map_ = Teuchos::rcp(new Map(static_cast<Tpetra::global_size_t>(a.n), GO(0), comm));
    // The CSR holds one triangle; KLU2 and Tacho take the whole matrix: mirror it.
    std::vector<std::vector<std::pair<GO, double>>> rows(a.n);
    for (long long r = 0; r < a.n; ++r)
      for (long long k = a.row_start[r]; k < a.row_start[r + 1]; ++k) {
        rows[r].emplace_back(a.column[k], a.value[k]);
        if (a.column[k] != r) rows[a.column[k]].emplace_back(r, a.value[k]);
      }
    Teuchos::Array<std::size_t> counts(a.n);
    for (long long r = 0; r < a.n; ++r) counts[r] = rows[r].size();
    matrix_ = Teuchos::rcp(new CrsMatrix(map_, counts()));
    std::vector<GO> columns;
    std::vector<double> values;
    for (long long r = 0; r < a.n; ++r) {
      columns.clear();
      values.clear();
      for (const auto& [column, value] : rows[r]) {
        columns.push_back(column);
        values.push_back(value);
      }
      matrix_->insertGlobalValues(GO(r), Teuchos::ArrayView<const GO>(columns), Teuchos::ArrayView<const double>(values));
    }
    matrix_->fillComplete();
    x_ = Teuchos::rcp(new MultiVector(map_, 1));
    b_ = Teuchos::rcp(new MultiVector(map_, 1));
    GRANET_REQUIRE(Amesos2::query(solver), "Amesos2 has no solver '" + solver + "' in this Trilinos build");
    solver_ = Amesos2::create<CrsMatrix, MultiVector>(solver, matrix_, x_, b_);
    solver_->symbolicFactorization().numericFactorization();
  }

  void solve(int n_rhs, const double* b, double* x) override {
    const auto n = static_cast<std::size_t>(map_->getNodeNumElements());
    auto bv = Teuchos::rcp(new MultiVector(map_, n_rhs));
    auto xv = Teuchos::rcp(new MultiVector(map_, n_rhs));
    {
      auto view = bv->getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (int j = 0; j < n_rhs; ++j)
        for (std::size_t i = 0; i < n; ++i) view(i, j) = b[j * n + i];
    }
    solver_->setB(bv);
    solver_->setX(xv);
    solver_->solve();
    auto view = xv->getLocalViewHost(Tpetra::Access::ReadOnly);
    for (int j = 0; j < n_rhs; ++j)
      for (std::size_t i = 0; i < n; ++i) x[j * n + i] = view(i, j);
  }

private:
  Teuchos::RCP<const Map> map_;
  Teuchos::RCP<CrsMatrix> matrix_;
  Teuchos::RCP<MultiVector> x_, b_;
  Teuchos::RCP<Amesos2::Solver<CrsMatrix, MultiVector>> solver_;
};

}  // namespace

std::unique_ptr<SerialFactorization> factorize_amesos2(const std::string& solver, const CsrMatrix& matrix) {
  return std::make_unique<Amesos2Factorization>(solver, matrix);
}

}  // namespace granet::solvers::detail
