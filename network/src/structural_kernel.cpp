#include "granet/network/structural_kernel.hpp"

#include <algorithm>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "granet/core/error.hpp"
#include "granet/network/rigidity_block.hpp"

namespace granet::network {
namespace {

/// Relative size below which a singular value of a grain's rows counts as zero. The rows are
/// O(1) for translations and O(R) / sqrt(I) ~ O(1) after scaling, so rounding leaves ~1e-15.
constexpr double kNullTolerance = 1e-9;

}  // namespace

std::size_t StructuralKernel::local_modes() const {
  std::size_t n = 0;
  for (const LocalKernel& k : local) n += static_cast<std::size_t>(k.basis.cols());
  return n;
}

StructuralKernel structural_kernel(const Packing& packing, const ContactNetwork& springs, const ElasticDofs& dofs,
                                   const VibrationOptions& options, const std::vector<double>& scale) {
  StructuralKernel kernel;
  const int per_grain = dofs_per_grain(options.frictionless);
  const int rows_per_contact = options.frictionless ? 1 : 3;
  kernel.dofs_per_grain = per_grain;
  kernel.springless = springs.n_rattlers;  // spring_network(): the grains without a spring
  // The nodes whose grains dofs knows: every node, or a part's own (its home grains', whose
  // contacts are all here).
  const std::size_t first_node = dofs.first_held_node, n_nodes = dofs.grain_of_node.size();
  kernel.first_node = first_node;

  // Each grain's rows of G, in scaled coordinates (columns divided by S).
  std::vector<std::vector<std::size_t>> contacts_of(n_nodes);
  for (std::size_t b = 0; b < springs.backbone.size(); ++b) {
    const Contact& c = springs.contacts[springs.backbone[b]];
    for (const std::size_t grain : {c.i, c.j}) {
      const auto node = static_cast<std::size_t>(dofs.node_of_grain[grain]);
      if (dofs.holds_node(node)) contacts_of[node - first_node].push_back(b);
    }
  }
  kernel.translation_blocks.assign(n_nodes, Eigen::MatrixXd());
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
  for (std::size_t held = 0; held < n_nodes; ++held) {
    const std::size_t node = first_node + held, grain = dofs.grain_of_node[held];
    const auto& mine = contacts_of[held];
    if (mine.size() == 1) ++kernel.one_contact;
    if (mine.size() == 2) ++kernel.two_contact;
    Eigen::MatrixXd rows(rows_per_contact * mine.size(), per_grain);
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const Contact& c = springs.contacts[springs.backbone[mine[k]]];
      const RigidityBlock g = rigidity_block(c, 0.5 * packing.diameter[c.i], 0.5 * packing.diameter[c.j]);
      const int first_column = c.i == grain ? 0 : 6;
      rows.middleRows(rows_per_contact * k, rows_per_contact) =
          g.grains.block(0, first_column, rows_per_contact, per_grain);
    }
    for (int col = 0; col < per_grain; ++col) rows.col(col) /= scale[held * per_grain + col];
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeFullV);
    const Eigen::VectorXd& s = svd.singularValues();
    const double largest = s.size() > 0 ? s[0] : 0.0;
    Eigen::Index rank = 0;
    while (rank < s.size() && s[rank] > kNullTolerance * largest) ++rank;
    Eigen::MatrixXd basis = svd.matrixV().rightCols(per_grain - rank);
    // Translations of this grain, less their part in its local modes.
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(per_grain, 3);
    for (int d = 0; d < 3; ++d) t(d, d) = scale[held * per_grain + d];
    t -= basis * (basis.transpose() * t);
    gram += t.transpose() * t;
    kernel.translation_blocks[held] = t;
    if (basis.cols() > 0) kernel.local.push_back({node, mine.size(), std::move(basis)});
  }
  double counts[2] = {static_cast<double>(kernel.one_contact), static_cast<double>(kernel.two_contact)};
  sum_over_parts(springs, counts, 2);
  sum_over_parts(springs, gram.data(), 9);
  kernel.one_contact = static_cast<std::size_t>(counts[0]);
  kernel.two_contact = static_cast<std::size_t>(counts[1]);
  // Orthonormal translations: t u_k / sqrt(mu_k) for the Gram matrix's eigenpairs (mu_k, u_k).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(gram);
  std::vector<int> kept;
  for (int k = 0; k < 3; ++k)
    if (eigen.eigenvalues()[k] > 1e-12 * gram.trace()) kept.push_back(k);
  kernel.translations = kept.size();
  Eigen::MatrixXd combine(3, kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k)
    combine.col(k) = eigen.eigenvectors().col(kept[k]) / std::sqrt(eigen.eigenvalues()[kept[k]]);
  for (auto& block : kernel.translation_blocks) block = block * combine;
  return kernel;
}

}  // namespace granet::network

namespace granet::network {

StructuralProjector::StructuralProjector(const StructuralKernel& kernel)
    : kernel_(kernel), local_of_node_(kernel.translation_blocks.size(), -1) {
  GRANET_ASSERT(kernel.first_node == 0, "StructuralProjector: the kernel of the whole network");
  for (std::size_t k = 0; k < kernel.local.size(); ++k) local_of_node_[kernel.local[k].node] = static_cast<long long>(k);
}

// The three below run on every vector an eigensolver applies its operator to, grain by grain:
// plain loops over the grain's few rows, since Eigen's products of these dynamic-size blocks
// allocated a temporary per grain (a fifth of a preconditioned LOBPCG run's time went to the
// allocator and the generic matrix-vector kernel).

void StructuralProjector::remove_local_modes(std::size_t first_node, std::size_t end_node, double* v) const {
  const int per = kernel_.dofs_per_grain;
  for (std::size_t node = first_node; node < end_node; ++node) {
    if (local_of_node_[node] < 0) continue;
    const Eigen::MatrixXd& basis = kernel_.local[static_cast<std::size_t>(local_of_node_[node])].basis;
    double* block = v + (node - first_node) * per;
    for (Eigen::Index m = 0; m < basis.cols(); ++m) {  // the columns are orthonormal
      const double* q = basis.col(m).data();
      double dot = 0.0;
      for (int r = 0; r < per; ++r) dot += q[r] * block[r];
      for (int r = 0; r < per; ++r) block[r] -= dot * q[r];
    }
  }
}

void StructuralProjector::translation_dots(std::size_t first_node, std::size_t end_node, const double* v, double* dots) const {
  const int per = kernel_.dofs_per_grain;
  const std::size_t t = kernel_.translations;
  std::fill(dots, dots + t, 0.0);
  for (std::size_t node = first_node; node < end_node; ++node) {
    const double* block = v + (node - first_node) * per;
    const double* columns = kernel_.translation_blocks[node].data();  // per x t, column-major
    for (std::size_t k = 0; k < t; ++k)
      for (int r = 0; r < per; ++r) dots[k] += columns[k * per + r] * block[r];
  }
}

void StructuralProjector::remove_translations(std::size_t first_node, std::size_t end_node, const double* coefficients,
                                              double* v) const {
  const int per = kernel_.dofs_per_grain;
  const std::size_t t = kernel_.translations;
  for (std::size_t node = first_node; node < end_node; ++node) {
    double* block = v + (node - first_node) * per;
    const double* columns = kernel_.translation_blocks[node].data();
    for (std::size_t k = 0; k < t; ++k)
      for (int r = 0; r < per; ++r) block[r] -= columns[k * per + r] * coefficients[k];
  }
}

}  // namespace granet::network
