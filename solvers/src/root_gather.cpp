#include "root_gather.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "granet/core/error.hpp"
#include "granet/network/rank_agreement.hpp"

namespace granet::solvers::detail {

RootGather::RootGather(const Teuchos::RCP<const tpetra::Map>& map) : map_(map), root_map_(map) {
  const auto comm = map->getComm();
  if (comm->getSize() == 1) return;
  const auto n = map->getGlobalNumElements();
  root_map_ = Teuchos::rcp(new tpetra::Map(n, comm->getRank() == 0 ? n : 0, tpetra::GlobalOrdinal(0), comm));
  importer_ = Teuchos::rcp(new tpetra::Import(map, root_map_));
}

Teuchos::RCP<const tpetra::CrsMatrix> RootGather::matrix(const tpetra::CrsMatrix& a) const {
  if (importer_ == Teuchos::null) return Teuchos::rcpFromRef(a);
  auto root = Teuchos::rcp(new tpetra::CrsMatrix(root_map_, 0));
  root->doImport(a, *importer_, Tpetra::INSERT);
  root->fillComplete(root_map_, root_map_);
  return root;
}

void RootGather::to_root(const tpetra::MultiVector& distributed, tpetra::MultiVector& root) const {
  if (importer_ == Teuchos::null) root.assign(distributed);
  else root.doImport(distributed, *importer_, Tpetra::INSERT);
}

void RootGather::from_root(const tpetra::MultiVector& root, tpetra::MultiVector& distributed) const {
  if (importer_ == Teuchos::null) distributed.assign(root);
  else distributed.doExport(root, *importer_, Tpetra::INSERT);
}

Eigen::MatrixXd RootGather::columns(const tpetra::MultiVector& v, const std::vector<int>& columns) const {
  tpetra::MultiVector root(root_map_, v.getNumVectors());
  to_root(v, root);
  Eigen::MatrixXd out;
  if (map_->getComm()->getRank() != 0) return out;
  const auto n = static_cast<Eigen::Index>(root_map_->getNodeNumElements());
  out.resize(n, static_cast<Eigen::Index>(columns.size()));
  auto view = root.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t j = 0; j < columns.size(); ++j)
    for (Eigen::Index r = 0; r < n; ++r) out(r, static_cast<Eigen::Index>(j)) = view(r, columns[j]);
  return out;
}

MPI_Comm raw_communicator(const tpetra::Comm& comm) {
  const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(&comm);
  GRANET_ASSERT(mpi, "solvers: the communicator is not an MPI communicator");
  return *mpi->getRawMpiComm();
}

void on_root(const tpetra::Comm& comm, const std::function<void()>& step) {
  const bool root = comm.getRank() == 0;
  network::agreed_step(raw_communicator(comm), [&] {
    if (root) step();
  });
}

void broadcast_from_root(const tpetra::Comm& comm, Eigen::MatrixXd& m) {
  long long shape[2] = {m.rows(), m.cols()};
  Teuchos::broadcast(comm, 0, 2, shape);
  if (comm.getRank() != 0) m.resize(shape[0], shape[1]);
  if (shape[0] * shape[1] > 0) Teuchos::broadcast(comm, 0, static_cast<int>(shape[0] * shape[1]), m.data());
}

}  // namespace granet::solvers::detail
