// The projector off the structural kernel, applied grain by grain (StructuralProjector), against
// the dense I - Q Q^T of the same orthonormal kernel: local modes of two grains and global
// translations, six and three unknowns a grain, on the whole vector and on a block of grains.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include <Eigen/QR>

#include "granet/network/structural_kernel.hpp"

namespace granet::network {
namespace {

/// A kernel of `nodes` grains: `local` orthonormal modes on grains 1 and 3 each, `translations`
/// global columns orthogonal to them, orthonormal over the whole vector (as structural_kernel
/// makes them).
StructuralKernel random_kernel(int per, std::size_t nodes, int local, int translations, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = normal(rng);
    return m;
  };
  StructuralKernel kernel;
  kernel.dofs_per_grain = per;
  kernel.translations = static_cast<std::size_t>(translations);
  Eigen::MatrixXd stacked = random(per * static_cast<Eigen::Index>(nodes), translations);
  for (const std::size_t node : {std::size_t{1}, std::size_t{3}}) {
    const Eigen::MatrixXd basis = Eigen::HouseholderQR<Eigen::MatrixXd>(random(per, local)).householderQ() *
                                  Eigen::MatrixXd::Identity(per, local);
    kernel.local.push_back({node, 2, basis});
    auto rows = stacked.middleRows(per * static_cast<Eigen::Index>(node), per);
    rows -= basis * (basis.transpose() * rows);
  }
  stacked = Eigen::HouseholderQR<Eigen::MatrixXd>(stacked).householderQ() *
            Eigen::MatrixXd::Identity(stacked.rows(), translations);
  for (std::size_t node = 0; node < nodes; ++node)
    kernel.translation_blocks.push_back(stacked.middleRows(per * static_cast<Eigen::Index>(node), per));
  return kernel;
}

/// Q: the kernel's columns over the whole vector.
Eigen::MatrixXd dense_kernel(const StructuralKernel& kernel) {
  const int per = kernel.dofs_per_grain;
  const auto n = static_cast<Eigen::Index>(per * kernel.translation_blocks.size());
  Eigen::Index local = 0;
  for (const LocalKernel& l : kernel.local) local += l.basis.cols();
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, local + static_cast<Eigen::Index>(kernel.translations));
  Eigen::Index column = 0;
  for (const LocalKernel& l : kernel.local) {
    q.block(per * static_cast<Eigen::Index>(l.node), column, per, l.basis.cols()) = l.basis;
    column += l.basis.cols();
  }
  for (std::size_t node = 0; node < kernel.translation_blocks.size(); ++node)
    q.block(per * static_cast<Eigen::Index>(node), local, per, q.cols() - local) = kernel.translation_blocks[node];
  return q;
}

/// The projector on v, the translations' dot products summed over two blocks of grains as two
/// MPI ranks would.
Eigen::VectorXd project(const StructuralKernel& kernel, Eigen::VectorXd v, std::size_t split) {
  const StructuralProjector projector(kernel);
  const std::size_t nodes = kernel.translation_blocks.size(), t = kernel.translations;
  const auto per = static_cast<std::size_t>(kernel.dofs_per_grain);
  // NaN: translation_dots must set its output, not add to it.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> first(t, nan), second(t, nan), total(t);
  projector.remove_local_modes(0, split, v.data());
  projector.remove_local_modes(split, nodes, v.data() + split * per);
  projector.translation_dots(0, split, v.data(), first.data());
  projector.translation_dots(split, nodes, v.data() + split * per, second.data());
  for (std::size_t k = 0; k < t; ++k) total[k] = first[k] + second[k];
  projector.remove_translations(0, split, total.data(), v.data());
  projector.remove_translations(split, nodes, total.data(), v.data() + split * per);
  return v;
}

TEST(StructuralProjector, IsTheDenseProjectorOffTheKernel) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  for (const auto& [per, local, translations] : {std::tuple{6, 2, 3}, std::tuple{6, 1, 2}, std::tuple{6, 3, 1}, std::tuple{3, 1, 3}}) {
    const std::size_t nodes = 5;
    const StructuralKernel kernel = random_kernel(per, nodes, local, translations, rng);
    const Eigen::MatrixXd q = dense_kernel(kernel);
    ASSERT_LT((q.transpose() * q - Eigen::MatrixXd::Identity(q.cols(), q.cols())).norm(), 1e-13);
    Eigen::VectorXd v(q.rows());
    for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = normal(rng);
    const Eigen::VectorXd expected = v - q * (q.transpose() * v);
    for (const std::size_t split : {std::size_t{0}, std::size_t{2}, nodes}) {
      const Eigen::VectorXd projected = project(kernel, v, split);
      EXPECT_LT((projected - expected).norm(), 1e-13 * v.norm()) << per << " " << local << " " << split;
      EXPECT_LT((q.transpose() * projected).norm(), 1e-13 * v.norm());
    }
  }
}

}  // namespace
}  // namespace granet::network
