#include "block_scaling.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <unordered_map>

#include "granet/core/error.hpp"

namespace granet::solvers::detail {
namespace {

using Matrix6 = BlockScaling::Matrix6;
using LocalOrdinal = tpetra::LocalOrdinal;

std::size_t owned_grains(const tpetra::CrsMatrix& a) {
  const std::size_t rows = a.getRowMap()->getNodeNumElements();
  GRANET_REQUIRE(rows % 6 == 0, "block scaling: the matrix must hold whole grains on each rank");
  return rows / 6;
}

/// The diagonal block of the grain whose first local row is `first`.
Matrix6 diagonal_block(const tpetra::CrsMatrix& a, LocalOrdinal first) {
  const auto& rows = *a.getRowMap();
  const auto& cols = *a.getColMap();
  const long long node = rows.getGlobalElement(first) / 6;
  Matrix6 block = Matrix6::Zero();
  for (int r = 0; r < 6; ++r) {
    GRANET_ASSERT(rows.getGlobalElement(first + r) == 6 * node + r, "block scaling: a grain's six rows are not consecutive");
    tpetra::CrsMatrix::local_inds_host_view_type indices;
    tpetra::CrsMatrix::values_host_view_type values;
    a.getLocalRowView(first + r, indices, values);
    for (std::size_t e = 0; e < indices.extent(0); ++e) {
      const long long column = cols.getGlobalElement(indices(e));
      if (column / 6 == node) block(r, static_cast<int>(column % 6)) = values(e);
    }
  }
  return block;
}

}  // namespace

BlockScaling::BlockScaling(const tpetra::CrsMatrix& a) {
  const std::size_t grains = owned_grains(a);
  factor_.resize(grains);
  for (std::size_t g = 0; g < grains; ++g) {
    const Matrix6 block = diagonal_block(a, static_cast<LocalOrdinal>(6 * g));
    const Eigen::LLT<Matrix6> llt(block);
    if (llt.info() == Eigen::Success) {
      factor_[g] = llt.matrixU();
    } else {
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
  const auto& cols = *a.getColMap();
  // D by rows (row 6i + r holds D_i(r, :)), brought to the column map: each entry's column grain.
  tpetra::MultiVector d_rows(a.getDomainMap(), 6);
  {
    auto view = d_rows.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (std::size_t g = 0; g < factor_.size(); ++g) {
      const Matrix6 d_g = d(g);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) view(6 * g + r, c) = d_g(r, c);
    }
  }
  tpetra::MultiVector d_columns(a.getColMap(), 6);
  if (const auto importer = a.getGraph()->getImporter(); importer.is_null())
    d_columns.assign(d_rows);  // the column map is the domain map
  else
    d_columns.doImport(d_rows, *importer, Tpetra::INSERT);
  const auto dc = d_columns.getLocalViewHost(Tpetra::Access::ReadOnly);

  a.resumeFill();
  std::unordered_map<long long, std::size_t> block_of_node;
  std::vector<Matrix6> blocks;
  std::vector<double> scaled;
  for (std::size_t g = 0; g < factor_.size(); ++g) {
    const auto first = static_cast<LocalOrdinal>(6 * g);
    const Matrix6 d_i_transpose = d(g).transpose();
    // The grain's six rows as 6x6 blocks by column grain, and where each block's D_j is.
    block_of_node.clear();
    blocks.clear();
    std::vector<std::array<LocalOrdinal, 6>> local_columns;
    for (int r = 0; r < 6; ++r) {
      tpetra::CrsMatrix::local_inds_host_view_type indices;
      tpetra::CrsMatrix::values_host_view_type values;
      a.getLocalRowView(first + r, indices, values);
      for (std::size_t e = 0; e < indices.extent(0); ++e) {
        const long long column = cols.getGlobalElement(indices(e));
        const auto [it, fresh] = block_of_node.try_emplace(column / 6, blocks.size());
        if (fresh) {
          blocks.push_back(Matrix6::Zero());
          local_columns.push_back({-1, -1, -1, -1, -1, -1});
        }
        blocks[it->second](r, static_cast<int>(column % 6)) = values(e);
        local_columns[it->second][column % 6] = indices(e);
      }
    }
    // B_ij = D_i^T A_ij D_j. D_j's row c is the column-map row of grain j's component c; where
    // the graph has no column c in these rows (a grounded translation), A_ij's column c is zero
    // and that row of D_j is not needed. B_ij's column c must then be zero too, as it is when
    // D_j does not couple the missing components to the others (the grounded grain's block is
    // block-diagonal): checked, since the graph could not hold a non-zero there.
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      Matrix6 d_j = Matrix6::Zero();
      for (int c = 0; c < 6; ++c) {
        const LocalOrdinal lc = local_columns[b][c];
        if (lc < 0) continue;
        for (int k = 0; k < 6; ++k) d_j(c, k) = dc(lc, k);
      }
      blocks[b] = d_i_transpose * blocks[b] * d_j;
      for (int c = 0; c < 6; ++c)
        GRANET_ASSERT(local_columns[b][c] >= 0 || blocks[b].col(c).isZero(0.0),
                      "block scaling: a scaled entry falls outside the matrix's graph");
    }
    for (int r = 0; r < 6; ++r) {
      tpetra::CrsMatrix::local_inds_host_view_type indices;
      tpetra::CrsMatrix::values_host_view_type values;
      a.getLocalRowView(first + r, indices, values);
      scaled.resize(indices.extent(0));
      std::vector<LocalOrdinal> columns(indices.extent(0));
      for (std::size_t e = 0; e < indices.extent(0); ++e) {
        const long long column = cols.getGlobalElement(indices(e));
        scaled[e] = blocks[block_of_node.at(column / 6)](r, static_cast<int>(column % 6));
        columns[e] = indices(e);
      }
      a.replaceLocalValues(first + r, Teuchos::ArrayView<const LocalOrdinal>(columns), Teuchos::ArrayView<const double>(scaled));
    }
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
