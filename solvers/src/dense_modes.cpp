// The dense path of compute_modes(): every eigenpair of A (LAPACK on rank 0), the zero modes
// apart, the mechanisms as the part of the numerical kernel outside the structural one.
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Map.hpp>

#include <Eigen/SVD>
#include <algorithm>

#include "eigen_internals.hpp"
#include "mode_metrics.hpp"
#include "root_gather.hpp"

namespace granet::solvers::detail {
namespace {

/// The structural kernel as dense orthonormal columns: translations, then local modes.
Eigen::MatrixXd structural_basis(const network::VibrationSystem& system, const network::StructuralKernel& kernel) {
  const int per_grain = system.dofs_per_grain();
  const auto n = static_cast<Eigen::Index>(system.n_unknowns());
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(kernel.in_matrix()));
  for (std::size_t node = 0; node < kernel.translation_blocks.size(); ++node) {
    const Eigen::MatrixXd& t = kernel.translation_blocks[node];
    if (t.cols() > 0) q.block(static_cast<Eigen::Index>(node) * per_grain, 0, per_grain, t.cols()) = t;
  }
  Eigen::Index column = static_cast<Eigen::Index>(kernel.translations);
  for (const network::LocalKernel& local : kernel.local) {
    q.block(static_cast<Eigen::Index>(local.node) * per_grain, column, per_grain, local.basis.cols()) = local.basis;
    column += local.basis.cols();
  }
  return q;
}

void broadcast_modes(const tpetra::Comm& comm, std::vector<Mode>& modes) {
  int count = static_cast<int>(modes.size());
  Teuchos::broadcast(comm, 0, &count);
  std::vector<double> packed(5 * static_cast<std::size_t>(count));
  if (comm.getRank() == 0)
    for (int k = 0; k < count; ++k) {
      const Mode& m = modes[k];
      const double fields[5] = {m.eigenvalue, m.angular_frequency, m.participation, m.rotational_share, m.residual};
      std::copy(fields, fields + 5, packed.begin() + 5 * k);
    }
  if (count > 0) Teuchos::broadcast(comm, 0, 5 * count, packed.data());
  modes.resize(count);
  for (int k = 0; k < count; ++k) modes[k] = {packed[5 * k], packed[5 * k + 1], packed[5 * k + 2], packed[5 * k + 3], packed[5 * k + 4]};
}

}  // namespace

void dense_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel, const ModesOptions& options,
                 ModeSpectrum& out) {
  const auto comm = system.map->getComm();
  const DenseEigen dense = dense_eigen(*system.matrix);
  out.spectrum.assign(dense.values.data(), dense.values.data() + dense.values.size());
  out.solves = 1;
  const double zero = options.zero_threshold * system.norm_bound;
  long long counts[1] = {0};
  // Rank 0 holds the dense eigenvectors: the residuals, the kernel and the kept vectors are made
  // there (n x n matrices again), and a failure there is every rank's.
  on_root(*comm, [&] {
    const Eigen::Index n = dense.values.size();
    const Eigen::MatrixXd residual = dense.matrix * dense.vectors - dense.vectors * dense.values.asDiagonal();
    std::vector<int> zero_columns, kept;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double lambda = dense.values[k];
      const double r = residual.col(k).norm() / system.norm_bound;
      out.max_residual = std::max(out.max_residual, r);
      if (lambda <= zero) {
        zero_columns.push_back(static_cast<int>(k));
        continue;
      }
      Mode mode;
      mode.eigenvalue = lambda;
      mode.residual = r;
      finish_mode(mode, mode_sums(dense.vectors.col(k).data(), static_cast<std::size_t>(n), system.dofs_per_grain()),
                  system.n_grains);
      if (!in_window(options, mode.angular_frequency)) continue;
      out.modes.push_back(mode);
      kept.push_back(static_cast<int>(k));
    }
    counts[0] = static_cast<long long>(zero_columns.size());
    // Mechanisms: the part of the numerical kernel outside the structural one.
    Eigen::MatrixXd z(n, static_cast<Eigen::Index>(zero_columns.size()));
    for (std::size_t j = 0; j < zero_columns.size(); ++j) z.col(static_cast<Eigen::Index>(j)) = dense.vectors.col(zero_columns[j]);
    if (kernel.in_matrix() > 0 && z.cols() > 0) {
      const Eigen::MatrixXd q = structural_basis(system, kernel);
      z -= q * (q.transpose() * z);
    }
    if (z.cols() > 0) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(z, Eigen::ComputeThinU);
      Eigen::Index m = 0;
      while (m < svd.singularValues().size() && svd.singularValues()[m] > 0.5) ++m;
      out.mechanisms = svd.matrixU().leftCols(m);
    }
    if (options.keep_vectors) {
      Eigen::MatrixXd y(n, static_cast<Eigen::Index>(kept.size()));
      for (std::size_t j = 0; j < kept.size(); ++j) y.col(static_cast<Eigen::Index>(j)) = dense.vectors.col(kept[j]);
      out.vectors = displacements(system, y);
    }
  });
  Teuchos::broadcast(*comm, 0, 1, counts);
  Teuchos::broadcast(*comm, 0, &out.max_residual);
  out.numerical_zero_modes = static_cast<std::size_t>(counts[0]);
  out.kernel_complete = true;
  broadcast_modes(*comm, out.modes);
  broadcast_from_root(*comm, out.mechanisms);
}

}  // namespace granet::solvers::detail
