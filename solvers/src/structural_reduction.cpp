#include "structural_reduction.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/QR>

#include "granet/core/error.hpp"
#include "granet/network/structural_kernel.hpp"
#include "granet/network/vibration_network.hpp"
#include "grain_rows.hpp"

namespace granet::solvers::detail {

StructuralReduction::StructuralReduction(const Packing& packing, const network::ContactNetwork& network,
                                         const network::ElasticSystem& system)
    : first_node_(system.layout.owned_nodes().begin), index_of_node_(system.dofs.n_nodes(), -1) {
  // The kernel is found in the scaled coordinates (u, R theta), where a grain's rows of G are O(1)
  // in every column, and brought back to (u, theta) before it is orthonormalised.
  std::vector<double> scale(6 * system.dofs.n_nodes(), 1.0);
  for (std::size_t node = 0; node < system.dofs.n_nodes(); ++node)
    for (int c = 3; c < 6; ++c) scale[6 * node + c] = 0.5 * packing.diameter[system.dofs.grain_of_node[node]];
  const network::ContactNetwork springs = network::spring_network(network, network::SpringSet::backbone);
  const network::StructuralKernel kernel =
      network::structural_kernel(packing, springs, system.dofs, network::VibrationOptions{}, scale);
  for (const network::LocalKernel& local : kernel.local) {
    if (system.grounded && local.node == system.dofs.grounded_node) continue;
    Eigen::MatrixXd n = local.basis;
    for (int c = 3; c < 6; ++c) n.row(c) /= scale[6 * local.node + c];
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(n);
    index_of_node_[local.node] = static_cast<int>(bases_.size());
    bases_.push_back(qr.householderQ() * Matrix6::Identity());
    kernel_size_.push_back(static_cast<int>(n.cols()));
    removed_ += static_cast<std::size_t>(n.cols());
  }
}

const StructuralReduction::Matrix6* StructuralReduction::basis(std::size_t node) const {
  const int k = index_of_node_[node];
  return k < 0 ? nullptr : &bases_[static_cast<std::size_t>(k)];
}

bool StructuralReduction::is_removed(std::size_t node, int component) const {
  const int k = index_of_node_[node];
  return k >= 0 && component < kernel_size_[static_cast<std::size_t>(k)];
}

Teuchos::RCP<tpetra::CrsMatrix> StructuralReduction::reduce(const tpetra::CrsMatrix& k_tilde) const {
  auto out = Teuchos::rcp(new tpetra::CrsMatrix(k_tilde, Teuchos::Copy));
  if (bases_.empty()) return out;
  out->resumeFill();
  const std::size_t n_rows = k_tilde.getRowMap()->getNodeNumElements();
  GRANET_REQUIRE(n_rows % 6 == 0, "structural reduction: K~ must hold whole grains on each rank");
  GrainRows rows;
  for (std::size_t first = 0; first < n_rows; first += 6) {
    rows.read(k_tilde, static_cast<tpetra::LocalOrdinal>(first));
    const auto node = static_cast<std::size_t>(rows.node());
    bool touched = basis(node) != nullptr;
    for (const GrainRows::Block& block : rows.blocks()) touched = touched || basis(static_cast<std::size_t>(block.node)) != nullptr;
    if (!touched) continue;
    for (GrainRows::Block& b : rows.blocks()) {
      const auto other = static_cast<std::size_t>(b.node);
      Matrix6& block = b.values;
      if (const Matrix6* q = basis(node)) block = q->transpose() * block;
      if (const Matrix6* q = basis(other)) block = block * *q;
      // The kernel rows and columns are zero up to round-off: make them exactly zero.
      for (int c = 0; c < 6; ++c) {
        if (is_removed(node, c)) block.row(c).setZero();
        if (is_removed(other, c)) block.col(c).setZero();
      }
      if (other == node) {
        // The decoupled entries: the mean of the grain's remaining diagonal, a stiffness of its scale.
        double trace = 0.0;
        int kept = 0;
        for (int c = 0; c < 6; ++c)
          if (!is_removed(node, c)) trace += block(c, c), ++kept;
        for (int c = 0; c < 6; ++c)
          if (is_removed(node, c)) block(c, c) = trace / kept;
      }
    }
    rows.write(*out);
  }
  out->fillComplete(k_tilde.getDomainMap(), k_tilde.getRangeMap());
  return out;
}

void StructuralReduction::transform(tpetra::MultiVector& v, bool transpose) const {
  auto view = v.getLocalViewHost(Tpetra::Access::ReadWrite);
  const std::size_t n_nodes = view.extent(0) / 6;
  for (std::size_t j = 0; j < view.extent(1); ++j)
    for (std::size_t local = 0; local < n_nodes; ++local) {
      const std::size_t node = first_node_ + local;
      const Matrix6* q = basis(node);
      if (!q) continue;
      Eigen::Matrix<double, 6, 1> x;
      for (int c = 0; c < 6; ++c) x[c] = view(6 * local + c, j);
      if (transpose) {
        x = q->transpose() * x;
        for (int c = 0; c < 6; ++c)
          if (is_removed(node, c)) x[c] = 0.0;
      } else {
        x = *q * x;
      }
      for (int c = 0; c < 6; ++c) view(6 * local + c, j) = x[c];
    }
}

void StructuralReduction::to_reduced(tpetra::MultiVector& v) const { transform(v, true); }
void StructuralReduction::from_reduced(tpetra::MultiVector& v) const { transform(v, false); }

}  // namespace granet::solvers::detail
