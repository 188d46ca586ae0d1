#include "structural_reduction.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/QR>
#include <map>

#include "granet/core/error.hpp"
#include "granet/network/structural_kernel.hpp"
#include "granet/network/vibration_network.hpp"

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
  const auto& rows = *k_tilde.getRowMap();
  const auto& cols = *k_tilde.getColMap();
  const std::size_t n_rows = rows.getNodeNumElements();
  GRANET_REQUIRE(n_rows % 6 == 0, "structural reduction: K~ must hold whole grains on each rank");
  for (std::size_t first = 0; first < n_rows; first += 6) {
    const auto node = static_cast<std::size_t>(rows.getGlobalElement(static_cast<int>(first)) / 6);
    // The node's 6 rows as 6x6 blocks by column node.
    std::map<std::size_t, Matrix6> blocks;
    std::map<std::size_t, std::vector<std::pair<int, int>>> where;  // (row in node, local column)
    bool touched = basis(node) != nullptr;
    for (int i = 0; i < 6; ++i) {
      tpetra::CrsMatrix::local_inds_host_view_type indices;
      tpetra::CrsMatrix::values_host_view_type values;
      k_tilde.getLocalRowView(static_cast<int>(first) + i, indices, values);
      for (std::size_t e = 0; e < indices.extent(0); ++e) {
        const long long column = cols.getGlobalElement(indices(e));
        const auto other = static_cast<std::size_t>(column / 6);
        auto [block, fresh] = blocks.try_emplace(other, Matrix6::Zero());
        block->second(i, static_cast<int>(column % 6)) = values(e);
        where[other].push_back({i, indices(e)});
        touched = touched || basis(other) != nullptr;
      }
    }
    if (!touched) continue;
    for (auto& [other, block] : blocks) {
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
      for (const auto& [i, local_column] : where[other]) {
        const long long column = cols.getGlobalElement(local_column);
        const double value = block(i, static_cast<int>(column % 6));
        out->replaceLocalValues(static_cast<int>(first) + i, Teuchos::tuple<int>(local_column), Teuchos::tuple<double>(value));
      }
    }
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
