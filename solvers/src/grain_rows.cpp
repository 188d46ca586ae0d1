#include "grain_rows.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include "granet/core/error.hpp"

namespace granet::solvers::detail {

void GrainRows::read(const tpetra::CrsMatrix& a, tpetra::LocalOrdinal first) {
  const auto& rows = *a.getRowMap();
  const auto& cols = *a.getColMap();
  first_ = first;
  node_ = rows.getGlobalElement(first) / 6;
  blocks_.clear();
  for (int r = 0; r < 6; ++r) {
    GRANET_ASSERT(rows.getGlobalElement(first + r) == 6 * node_ + r, "grain rows: a grain's six rows are not consecutive");
    tpetra::CrsMatrix::local_inds_host_view_type indices;
    tpetra::CrsMatrix::values_host_view_type values;
    a.getLocalRowView(first + r, indices, values);
    block_of_entry_[r].resize(indices.extent(0));
    for (std::size_t e = 0; e < indices.extent(0); ++e) {
      const long long column = cols.getGlobalElement(indices(e));
      const int c = static_cast<int>(column % 6);
      // A grain has some 10-20 neighbours: a linear search.
      std::size_t b = 0;
      while (b < blocks_.size() && blocks_[b].node != column / 6) ++b;
      if (b == blocks_.size())
        blocks_.push_back({column / 6, Matrix6::Zero(), Eigen::Matrix<bool, 6, 6>::Constant(false), {-1, -1, -1, -1, -1, -1}});
      blocks_[b].values(r, c) = values(e);
      blocks_[b].present(r, c) = true;
      blocks_[b].local_column[static_cast<std::size_t>(c)] = indices(e);
      block_of_entry_[r][e] = b;
    }
  }
}

void GrainRows::write(tpetra::CrsMatrix& a) {
  const auto& cols = *a.getColMap();
  for (const Block& block : blocks_)
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        GRANET_ASSERT(block.present(r, c) || block.values(r, c) == 0.0, "grain rows: a value falls outside the matrix's graph");
  for (int r = 0; r < 6; ++r) {
    tpetra::CrsMatrix::local_inds_host_view_type indices;
    tpetra::CrsMatrix::values_host_view_type values;
    a.getLocalRowView(first_ + r, indices, values);
    GRANET_ASSERT(indices.extent(0) == block_of_entry_[r].size(), "grain rows: the matrix written is not the one read");
    values_.resize(indices.extent(0));
    for (std::size_t e = 0; e < indices.extent(0); ++e)
      values_[e] = blocks_[block_of_entry_[r][e]].values(r, static_cast<int>(cols.getGlobalElement(indices(e)) % 6));
    const auto n = static_cast<tpetra::LocalOrdinal>(indices.extent(0));
    GRANET_ASSERT(a.replaceLocalValues(first_ + r, n, values_.data(), indices.data()) == n,
                  "grain rows: an entry could not be replaced");
  }
}

}  // namespace granet::solvers::detail
