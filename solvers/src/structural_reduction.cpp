#include "structural_reduction.hpp"

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/QR>
#include <algorithm>

#include "granet/core/error.hpp"
#include "granet/network/structural_kernel.hpp"
#include "granet/network/vibration_network.hpp"
#include "grain_rows.hpp"

namespace granet::solvers::detail {

StructuralReduction::StructuralReduction(const Packing& packing, const network::ContactNetwork& network,
                                         const network::ElasticSystem& system)
    : first_node_(system.layout.owned_nodes().begin) {
  // The kernel is found in the scaled coordinates (u, R theta), where a grain's rows of G are O(1)
  // in every column, and brought back to (u, theta) before it is orthonormalised.
  // Of the nodes whose grains the numbering holds (a part's own), from first_held_node on.
  const std::size_t first_held = system.dofs.first_held_node, n_held = system.dofs.grain_of_node.size();
  std::vector<double> scale(6 * n_held, 1.0);
  for (std::size_t held = 0; held < n_held; ++held)
    for (int c = 3; c < 6; ++c) scale[6 * held + c] = 0.5 * packing.diameter[system.dofs.grain_of_node[held]];
  // The backbone's springs are the network's own contacts (spring_network would copy them).
  const network::StructuralKernel kernel =
      network::structural_kernel(packing, network, system.dofs, network::VibrationOptions{}, scale);
  for (const network::LocalKernel& local : kernel.local) {
    if (system.grounded && local.node == system.dofs.grounded_node) continue;
    Eigen::MatrixXd n = local.basis;
    for (int c = 3; c < 6; ++c) n.row(c) /= scale[6 * (local.node - first_held) + c];
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(n);
    add_basis(local.node, qr.householderQ() * Matrix6::Identity(), static_cast<int>(n.cols()));
    removed_ += static_cast<std::size_t>(n.cols());
  }
  double removed = static_cast<double>(removed_);
  network::sum_over_parts(network, &removed, 1);
  // A part found the bases of its own grains: its neighbours' come from their owners.
  if (network.is_part() && network.part.n_ranks > 1) import_neighbour_bases(system);
  removed_ = static_cast<std::size_t>(removed);
  // In node order, for the lookups by node: the own bases came ascending (the kernel's order,
  // which import_neighbour_bases relies on), the neighbours' after them.
  std::sort(bases_.begin(), bases_.end(), [](const NodeBasis& a, const NodeBasis& b) { return a.node < b.node; });
}

void StructuralReduction::add_basis(std::size_t node, const Matrix6& q, int kernel_size) {
  bases_.push_back({node, q, kernel_size});
}

void StructuralReduction::import_neighbour_bases(const network::ElasticSystem& system) {
  // Per owned grain, its six rows hold Q (six columns) and, in its first row, its kernel size
  // (column 6; 0 for Q = I). Imported onto the neighbours' rows, their Q bit for bit.
  tpetra::MultiVector owned(system.map, 7);
  const network::NodeRange nodes = system.layout.owned_nodes();
  {
    auto view = owned.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (std::size_t node = nodes.begin; node < nodes.end; ++node) {
      const Matrix6* q = basis(node);
      if (q == nullptr) continue;
      const std::size_t row = 6 * (node - nodes.begin);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) view(row + r, c) = (*q)(r, c);
      view(row, 6) = basis_of(node)->kernel_size;
    }
  }
  // The other grains K~'s owned rows couple to: the columns of its column map beyond the owned
  // rows (not only the layout's ghosts, which are those of the contacts this rank assembles).
  std::vector<std::size_t> neighbours;
  const auto columns = system.k_tilde->getColMap()->getNodeElementList();
  for (const long long column : columns) {
    const auto node = static_cast<std::size_t>(column / 6);
    if (!nodes.contains(node)) neighbours.push_back(node);
  }
  std::sort(neighbours.begin(), neighbours.end());
  neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
  std::vector<long long> ids;
  ids.reserve(6 * neighbours.size());
  for (const std::size_t node : neighbours)
    for (int c = 0; c < 6; ++c) ids.push_back(system.dofs.dof(node, c));
  const auto neighbour_map = Teuchos::rcp(new tpetra::Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                                                          Teuchos::ArrayView<const long long>(ids.data(), ids.size()), 0,
                                                          system.map->getComm()));
  tpetra::MultiVector imported(neighbour_map, 7);
  imported.doImport(owned, tpetra::Import(system.map, neighbour_map), Tpetra::INSERT);
  const auto view = imported.getLocalViewHost(Tpetra::Access::ReadOnly);
  std::size_t row = 0;
  for (const std::size_t node : neighbours) {
    const int kernel_size = static_cast<int>(view(row, 6));
    if (kernel_size > 0) {
      Matrix6 q;
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) q(r, c) = view(row + r, c);
      add_basis(node, q, kernel_size);
    }
    row += 6;
  }
}

const StructuralReduction::NodeBasis* StructuralReduction::basis_of(std::size_t node) const {
  const auto at = std::lower_bound(bases_.begin(), bases_.end(), node,
                                   [](const NodeBasis& b, std::size_t n) { return b.node < n; });
  return at != bases_.end() && at->node == node ? &*at : nullptr;
}

const StructuralReduction::Matrix6* StructuralReduction::basis(std::size_t node) const {
  const NodeBasis* b = basis_of(node);
  return b ? &b->q : nullptr;
}

bool StructuralReduction::is_removed(std::size_t node, int component) const {
  const NodeBasis* b = basis_of(node);
  return b && component < b->kernel_size;
}

Teuchos::RCP<tpetra::CrsMatrix> StructuralReduction::reduce(const tpetra::CrsMatrix& k_tilde) const {
  auto out = Teuchos::rcp(new tpetra::CrsMatrix(k_tilde, Teuchos::Copy));
  // removed_ is the whole network's: every rank fills its copy alike, bases or not (the
  // fill-complete below is collective).
  if (removed_ == 0) return out;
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
