// MueLu in a translation unit of its own: its headers are the heaviest granet includes.
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>

#include "granet/network/tpetra_types.hpp"
#include "solver_internals.hpp"

namespace granet::solvers {
namespace {

using Operator = Tpetra::Operator<double>;

/// MueLu 13.2's hierarchy keeps work vectors of the width of its first apply and fails on any
/// other; Belos's block and pseudo-block CG drop converged columns and apply it to fewer, and a
/// caller may apply it to a wider block than its first. This applies it to blocks of the first
/// width only: narrower ones padded with zero columns, wider ones in pieces.
class FixedWidthPreconditioner final : public Operator {
public:
  explicit FixedWidthPreconditioner(const Teuchos::RCP<Operator>& inner) : inner_(inner) {}
  Teuchos::RCP<const tpetra::Map> getDomainMap() const override { return inner_->getDomainMap(); }
  Teuchos::RCP<const tpetra::Map> getRangeMap() const override { return inner_->getRangeMap(); }
  void apply(const tpetra::MultiVector& x, tpetra::MultiVector& y, Teuchos::ETransp mode, double alpha,
             double beta) const override {
    const std::size_t columns = x.getNumVectors();
    if (width_ == 0) width_ = columns;
    if (columns == width_) return inner_->apply(x, y, mode, alpha, beta);
    tpetra::MultiVector padded_x(x.getMap(), width_), padded_y(y.getMap(), width_);
    for (std::size_t first = 0; first < columns; first += width_) {
      const std::size_t piece = std::min(width_, columns - first);
      padded_x.putScalar(0.0);
      for (std::size_t j = 0; j < piece; ++j) padded_x.getVectorNonConst(j)->assign(*x.getVector(first + j));
      inner_->apply(padded_x, padded_y, mode, 1.0, 0.0);
      for (std::size_t j = 0; j < piece; ++j) y.getVectorNonConst(first + j)->update(alpha, *padded_y.getVector(j), beta);
    }
  }

private:
  Teuchos::RCP<Operator> inner_;
  mutable std::size_t width_ = 0;
};

}  // namespace

Teuchos::RCP<Tpetra::Operator<double>> make_muelu_preconditioner(const Teuchos::RCP<const tpetra::CrsMatrix>& matrix,
                                                                  Teuchos::ParameterList& parameters, int* levels) {
  Teuchos::RCP<Tpetra::Operator<double>> op = Teuchos::rcp_const_cast<tpetra::CrsMatrix>(matrix);
  const auto hierarchy = MueLu::CreateTpetraPreconditioner(op, parameters);
  if (levels) *levels = hierarchy->GetHierarchy()->GetNumLevels();
  return Teuchos::rcp(new FixedWidthPreconditioner(hierarchy));
}

}  // namespace granet::solvers
