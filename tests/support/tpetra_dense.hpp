#pragma once
// Dense copies of distributed Tpetra objects, on every rank, for comparison with references.
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/Core>

#include "granet/network/tpetra_types.hpp"

namespace granet::testing {

/// Every entry of a distributed matrix (duplicates summed), on all ranks.
inline Eigen::MatrixXd to_dense(const tpetra::CrsMatrix& a, long rows, long columns) {
  Eigen::MatrixXd local = Eigen::MatrixXd::Zero(rows, columns), global(rows, columns);
  const auto row_map = a.getRowMap();
  const auto col_map = a.getColMap();
  for (std::size_t r = 0; r < row_map->getNodeNumElements(); ++r) {
    tpetra::CrsMatrix::local_inds_host_view_type indices;
    tpetra::CrsMatrix::values_host_view_type values;
    a.getLocalRowView(static_cast<int>(r), indices, values);
    for (std::size_t k = 0; k < indices.extent(0); ++k)
      local(row_map->getGlobalElement(static_cast<int>(r)), col_map->getGlobalElement(indices(k))) += values(k);
  }
  Teuchos::reduceAll<int, double>(*a.getComm(), Teuchos::REDUCE_SUM, static_cast<int>(rows * columns), local.data(),
                                  global.data());
  return global;
}

/// Every entry of a distributed MultiVector on a one-to-one map, on all ranks.
inline Eigen::MatrixXd to_dense(const tpetra::MultiVector& v, long rows) {
  const long columns = static_cast<long>(v.getNumVectors());
  Eigen::MatrixXd local = Eigen::MatrixXd::Zero(rows, columns), global(rows, columns);
  const auto view = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t r = 0; r < view.extent(0); ++r)
    for (long c = 0; c < columns; ++c) local(v.getMap()->getGlobalElement(static_cast<int>(r)), c) = view(r, c);
  Teuchos::reduceAll<int, double>(*v.getMap()->getComm(), Teuchos::REDUCE_SUM, static_cast<int>(rows * columns),
                                  local.data(), global.data());
  return global;
}

}  // namespace granet::testing
