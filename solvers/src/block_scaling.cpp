#include "block_scaling.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/Cholesky>
#include <array>
#include <cmath>

#include "granet/core/error.hpp"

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
  GRANET_ASSERT(a.getDomainMap()->isSameAs(*a.getRowMap()), "block scaling: the domain map is not the row map");
  const std::size_t grains = owned_grains(a);
  factor_.resize(grains);
  for (std::size_t g = 0; g < grains; ++g) {
    const Matrix6 block = diagonal_block(a, static_cast<LocalOrdinal>(6 * g));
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
  const auto& cols = *a.getColMap();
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

  // Per grain: its six rows as 6x6 blocks by column grain (a grain has some 10-20 neighbours,
  // found by a linear search), which entries the graph holds, and each entry's block.
  struct Block {
    long long node;
    Matrix6 values;
    Eigen::Matrix<bool, 6, 6> present;
    std::array<LocalOrdinal, 6> local_column;  ///< of each component, -1 if in none of the rows
  };
  std::vector<Block> blocks;
  std::array<std::vector<std::size_t>, 6> block_of_entry;
  std::vector<double> scaled;
  a.resumeFill();
  for (std::size_t g = 0; g < factor_.size(); ++g) {
    const auto first = static_cast<LocalOrdinal>(6 * g);
    const Matrix6 d_i_transpose = d_owned[g].transpose();
    blocks.clear();
    for (int r = 0; r < 6; ++r) {
      tpetra::CrsMatrix::local_inds_host_view_type indices;
      tpetra::CrsMatrix::values_host_view_type values;
      a.getLocalRowView(first + r, indices, values);
      block_of_entry[r].resize(indices.extent(0));
      for (std::size_t e = 0; e < indices.extent(0); ++e) {
        const long long column = cols.getGlobalElement(indices(e));
        const int c = static_cast<int>(column % 6);
        std::size_t b = 0;
        while (b < blocks.size() && blocks[b].node != column / 6) ++b;
        if (b == blocks.size())
          blocks.push_back({column / 6, Matrix6::Zero(), Eigen::Matrix<bool, 6, 6>::Constant(false), {-1, -1, -1, -1, -1, -1}});
        blocks[b].values(r, c) = values(e);
        blocks[b].present(r, c) = true;
        blocks[b].local_column[static_cast<std::size_t>(c)] = indices(e);
        block_of_entry[r][e] = b;
      }
    }
    // B_ij = D_i^T A_ij D_j. D_j's row c is the column-map row of grain j's component c; where
    // no row holds column c (a grounded translation of a neighbour), A_ij's column c is zero and
    // that row of D_j is not needed. The graph may lack entries of B_ij too (the grounded
    // grain's translation rows hold only their diagonal); the scaled value there must be zero,
    // which it is because those components come first and D is upper triangular — checked,
    // since the graph could not hold anything else.
    for (Block& block : blocks) {
      Matrix6 d_j = Matrix6::Zero();
      for (int c = 0; c < 6; ++c)
        if (const LocalOrdinal lc = block.local_column[static_cast<std::size_t>(c)]; lc >= 0)
          for (int k = 0; k < 6; ++k) d_j(c, k) = dc(lc, k);
      block.values = d_i_transpose * block.values * d_j;
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c)
          GRANET_ASSERT(block.present(r, c) || block.values(r, c) == 0.0,
                        "block scaling: a scaled entry falls outside the matrix's graph");
    }
    for (int r = 0; r < 6; ++r) {
      tpetra::CrsMatrix::local_inds_host_view_type indices;
      tpetra::CrsMatrix::values_host_view_type values;
      a.getLocalRowView(first + r, indices, values);
      scaled.resize(indices.extent(0));
      for (std::size_t e = 0; e < indices.extent(0); ++e) {
        const long long column = cols.getGlobalElement(indices(e));
        scaled[e] = blocks[block_of_entry[r][e]].values(r, static_cast<int>(column % 6));
      }
      const auto n = static_cast<LocalOrdinal>(indices.extent(0));
      GRANET_ASSERT(a.replaceLocalValues(first + r, n, scaled.data(), indices.data()) == n,
                    "block scaling: an entry could not be replaced");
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
