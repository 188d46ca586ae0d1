#include "block_scaling.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/Cholesky>
#include <cmath>

#include "granet/core/error.hpp"
#include "grain_rows.hpp"

namespace granet::solvers::detail {
namespace {

using Matrix6 = BlockScaling::Matrix6;
using LocalOrdinal = tpetra::LocalOrdinal;

/// The smallest pivot of a grain's block, as a part of its diagonal entry, taken as definite.
constexpr double kPivotFloor = 1e-12;

std::size_t owned_grains(const tpetra::CrsMatrix& a) {
  const std::size_t rows = a.getRowMap()->getNodeNumElements();
  GRANET_REQUIRE(rows % 6 == 0, "block scaling: the matrix must hold whole grains on each rank");
  return rows / 6;
}

/// The block of `rows` on their own grain.
Matrix6 diagonal_block(const GrainRows& rows) {
  for (const GrainRows::Block& block : rows.blocks())
    if (block.node == rows.node()) return block.values;
  return Matrix6::Zero();
}

}  // namespace

BlockScaling::BlockScaling(const tpetra::CrsMatrix& a) {
  GRANET_ASSERT(a.getDomainMap()->isSameAs(*a.getRowMap()), "block scaling: the domain map is not the row map");
  const std::size_t grains = owned_grains(a);
  factor_.resize(grains);
  GrainRows rows;
  for (std::size_t g = 0; g < grains; ++g) {
    rows.read(a, static_cast<LocalOrdinal>(6 * g));
    const Matrix6 block = diagonal_block(rows);
    const Eigen::LLT<Matrix6> llt(block);
    // A pivot L_kk^2 that is a tiny part of its K_kk is a nearly dependent direction (a mode the
    // reduction missed leaves a small positive pivot, not a failure): D would be huge there.
    bool definite = llt.info() == Eigen::Success;
    if (definite) {
      factor_[g] = llt.matrixU();
      for (int k = 0; k < 6; ++k) definite = definite && factor_[g](k, k) * factor_[g](k, k) > kPivotFloor * block(k, k);
    }
    if (!definite) {
      ++indefinite_;
      factor_[g].setIdentity();
      for (int c = 0; c < 6; ++c)
        if (block(c, c) > 0.0) factor_[g](c, c) = std::sqrt(block(c, c));
    }
  }
}

BlockScaling::Matrix6 BlockScaling::d(std::size_t grain) const {
  return factor_[grain].triangularView<Eigen::Upper>().solve(Matrix6::Identity());
}

void BlockScaling::scale(tpetra::CrsMatrix& a) const {
  // D by rows (row 6i + r holds D_i(r, :)), brought to the column map: each entry's column grain.
  std::vector<Matrix6> d_owned(factor_.size());
  tpetra::MultiVector d_rows(a.getDomainMap(), 6);
  {
    auto view = d_rows.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (std::size_t g = 0; g < factor_.size(); ++g) {
      d_owned[g] = d(g);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) view(6 * g + r, c) = d_owned[g](r, c);
    }
  }
  tpetra::MultiVector d_columns(a.getColMap(), 6);
  if (const auto importer = a.getGraph()->getImporter(); importer.is_null())
    d_columns.assign(d_rows);  // the column map is the domain map
  else
    d_columns.doImport(d_rows, *importer, Tpetra::INSERT);
  const auto dc = d_columns.getLocalViewHost(Tpetra::Access::ReadOnly);

  GrainRows rows;
  a.resumeFill();
  for (std::size_t g = 0; g < factor_.size(); ++g) {
    rows.read(a, static_cast<LocalOrdinal>(6 * g));
    const Matrix6 d_i_transpose = d_owned[g].transpose();
    // B_ij = D_i^T A_ij D_j. D_j's row c is the column-map row of grain j's component c; where
    // no row holds column c (a grounded translation of a neighbour), A_ij's column c is zero and
    // that row of D_j is not needed. The graph may lack entries of B_ij too (the grounded
    // grain's translation rows hold only their diagonal); the scaled value there is zero
    // because those components come first and D is upper triangular (GrainRows::write checks).
    for (GrainRows::Block& block : rows.blocks()) {
      Matrix6 d_j = Matrix6::Zero();
      for (int c = 0; c < 6; ++c)
        if (const LocalOrdinal lc = block.local_column[static_cast<std::size_t>(c)]; lc >= 0)
          for (int k = 0; k < 6; ++k) d_j(c, k) = dc(lc, k);
      block.values = d_i_transpose * block.values * d_j;
    }
    rows.write(a);
  }
  a.fillComplete(a.getDomainMap(), a.getRangeMap());
}

void BlockScaling::apply(tpetra::MultiVector& v, Action action) const {
  auto view = v.getLocalViewHost(Tpetra::Access::ReadWrite);
  GRANET_ASSERT(view.extent(0) == 6 * factor_.size(), "block scaling: the vector is not on the matrix's rows");
  Eigen::Matrix<double, 6, 1> x;
  for (std::size_t j = 0; j < view.extent(1); ++j)
    for (std::size_t g = 0; g < factor_.size(); ++g) {
      for (int c = 0; c < 6; ++c) x[c] = view(6 * g + c, j);
      const auto u = factor_[g].triangularView<Eigen::Upper>();  // L^T
      switch (action) {
        case Action::rhs: u.transpose().solveInPlace(x); break;  // D^T b = L^-1 b
        case Action::to_scaled: x = u * x; break;                // D^-1 x = L^T x
        case Action::from_scaled: u.solveInPlace(x); break;      // D y = L^-T y
      }
      for (int c = 0; c < 6; ++c) view(6 * g + c, j) = x[c];
    }
}

void BlockScaling::to_scaled_rhs(tpetra::MultiVector& b) const { apply(b, Action::rhs); }
void BlockScaling::to_scaled_solution(tpetra::MultiVector& x) const { apply(x, Action::to_scaled); }
void BlockScaling::from_scaled(tpetra::MultiVector& y) const { apply(y, Action::from_scaled); }

}  // namespace granet::solvers::detail
