#pragma once
// Private to solvers/: moving distributed objects onto rank 0 and back, for what works on one
// process (the direct solver's factorization, the dense eigensolver) and for the eigenvectors
// the modes hand out. On one rank nothing moves.
#include <mpi.h>

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "granet/network/tpetra_types.hpp"

namespace granet::solvers::detail {

class RootGather {
public:
  /// Collective. `map`: the distributed row map.
  explicit RootGather(const Teuchos::RCP<const tpetra::Map>& map);

  /// Every row on rank 0, none elsewhere (`map` itself on one rank).
  const Teuchos::RCP<const tpetra::Map>& root_map() const { return root_map_; }
  /// The whole of `a` on rank 0, fill-complete (on one rank, `a` itself). Collective.
  Teuchos::RCP<const tpetra::CrsMatrix> matrix(const tpetra::CrsMatrix& a) const;
  /// distributed -> root and root -> distributed, same columns. Collective.
  void to_root(const tpetra::MultiVector& distributed, tpetra::MultiVector& root) const;
  void from_root(const tpetra::MultiVector& root, tpetra::MultiVector& distributed) const;
  /// The chosen columns of `v` as a dense matrix on rank 0 (empty elsewhere). Collective.
  Eigen::MatrixXd columns(const tpetra::MultiVector& v, const std::vector<int>& columns) const;

private:
  Teuchos::RCP<const tpetra::Map> map_, root_map_;
  Teuchos::RCP<const tpetra::Import> importer_;  ///< null on one rank
};

/// The MPI communicator under `comm` (granet's are Teuchos::MpiComm; InternalError otherwise).
MPI_Comm raw_communicator(const tpetra::Comm& comm);

/// Runs `step` on rank 0 only (the work that is done there: factorization, solve, dense
/// eigensolver) and makes its failure every rank's: the others wait and then throw the same
/// error (rank_agreement.hpp). Collective.
void on_root(const tpetra::Comm& comm, const std::function<void()>& step);

/// `m` of rank 0, shape included, on every rank.
void broadcast_from_root(const tpetra::Comm& comm, Eigen::MatrixXd& m);

}  // namespace granet::solvers::detail
