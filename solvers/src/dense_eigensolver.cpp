// The dense reference: A gathered onto rank 0 and diagonalised by LAPACK's divide-and-conquer
// dsyevd (the optimised BLAS does its heavy lifting).
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include "eigen_internals.hpp"
#include "granet/core/error.hpp"
#include "granet/core/test_failure.hpp"
#include "root_gather.hpp"

extern "C" void dsyevd_(const char* jobz, const char* uplo, const int* n, double* a, const int* lda, double* w,
                        double* work, const int* lwork, int* iwork, const int* liwork, int* info);

namespace granet::solvers::detail {

DenseEigen dense_eigen(const tpetra::CrsMatrix& a) {
  const auto comm = a.getComm();
  const auto n = static_cast<long long>(a.getRowMap()->getGlobalNumElements());
  DenseEigen out;
  const Teuchos::RCP<const tpetra::CrsMatrix> whole = RootGather(a.getRowMap()).matrix(a);
  out.values.resize(n);
  // The n x n matrix lives on rank 0 alone: the allocation that fails there first.
  on_root(*comm, [&] {
    inject_test_failure("alloc");
    int info = 0;
    out.matrix = Eigen::MatrixXd::Zero(n, n);
    const auto local = whole->getLocalMatrixHost();
    const auto columns = whole->getColMap();
    for (long long r = 0; r < n; ++r)
      for (auto k = local.graph.row_map(r); k < local.graph.row_map(r + 1); ++k)
        out.matrix(r, columns->getGlobalElement(local.graph.entries(k))) += local.values(k);
    out.vectors = 0.5 * (out.matrix + out.matrix.transpose());
    const int size = static_cast<int>(n);
    if (size > 0) {
      int lwork = -1, liwork = -1, iwork_query = 0;
      double work_query = 0.0;
      dsyevd_("V", "L", &size, out.vectors.data(), &size, out.values.data(), &work_query, &lwork, &iwork_query, &liwork,
              &info);
      lwork = static_cast<int>(work_query);
      liwork = iwork_query;
      std::vector<double> work(static_cast<std::size_t>(std::max(1, lwork)));
      std::vector<int> iwork(static_cast<std::size_t>(std::max(1, liwork)));
      dsyevd_("V", "L", &size, out.vectors.data(), &size, out.values.data(), work.data(), &lwork, iwork.data(), &liwork,
              &info);
    }
    if (info != 0) throw NumericalError("LAPACK dsyevd failed (info " + std::to_string(info) + ")");
  });
  Teuchos::broadcast(*comm, 0, static_cast<int>(n), out.values.data());
  return out;
}

}  // namespace granet::solvers::detail
