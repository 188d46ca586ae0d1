// Assembly of K~, L^T and k (seed eqs. 9 and A6) as Tpetra objects.
#include "granet/network/elastic_system.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Export.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <numeric>

namespace granet::network {
namespace {

using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Matrix12x6 = Eigen::Matrix<double, 12, 6>;

/// Contiguous block of nodes of one rank.
struct NodeRange {
  std::size_t begin, end;
};

NodeRange node_range(int rank, std::size_t n_nodes, int n_ranks) {
  const std::size_t base = n_nodes / n_ranks, extra = n_nodes % n_ranks, r = static_cast<std::size_t>(rank);
  const std::size_t begin = r * base + std::min(r, extra);
  return {begin, begin + base + (r < extra ? 1 : 0)};
}

/// The 6x6 blocks a rank adds to the rows of one node: the diagonal block and one per neighbour.
struct NodeBlocks {
  std::vector<std::size_t> column_nodes;
  std::vector<Matrix6> blocks;
  Matrix6& at(std::size_t node) {
    for (std::size_t k = 0; k < column_nodes.size(); ++k)
      if (column_nodes[k] == node) return blocks[k];
    column_nodes.push_back(node);
    blocks.push_back(Matrix6::Zero());
    return blocks.back();
  }
};

}  // namespace

int owner_of_node(std::size_t node, std::size_t n_nodes, int n_ranks) {
  const std::size_t base = n_nodes / n_ranks, extra = n_nodes % n_ranks;
  if (node < extra * (base + 1)) return static_cast<int>(node / (base + 1));
  return static_cast<int>(extra + (node - extra * (base + 1)) / base);
}

ContactBlocks contact_blocks(const Packing& packing, const ContactNetwork& network, const ElasticDofs& dofs,
                             const StiffnessOptions& stiffness) {
  ContactBlocks out;
  out.stiffness = backbone_stiffnesses(packing, network, stiffness);
  const std::size_t nb = network.backbone.size();
  out.blocks.reserve(nb);
  out.node_i.resize(nb);
  out.node_j.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const Contact& c = network.contacts[network.backbone[b]];
    out.blocks.push_back(rigidity_block(c, 0.5 * packing.diameter[c.i], 0.5 * packing.diameter[c.j]));
    out.node_i[b] = static_cast<std::size_t>(dofs.node_of_grain[c.i]);
    out.node_j[b] = static_cast<std::size_t>(dofs.node_of_grain[c.j]);
  }
  return out;
}

ElasticSystem assemble_elastic_system(const tpetra::CommPtr& comm, const Packing& packing,
                                      const ContactNetwork& network, const StiffnessOptions& stiffness,
                                      const AssemblyOptions& options) {
  using GO = tpetra::GlobalOrdinal;
  ElasticSystem system;
  system.dofs = number_elastic_dofs(packing, network);
  system.volume = packing.cell.volume();
  system.n_contacts = network.backbone.size();
  system.n_two_coordinated = count_two_coordinated(network, packing.n_grains());
  system.grounded = options.ground;
  const ElasticDofs& dofs = system.dofs;
  const std::size_t n_nodes = dofs.n_nodes();
  const int rank = comm->getRank(), n_ranks = comm->getSize();
  const NodeRange mine = node_range(rank, n_nodes, n_ranks);
  system.map = Teuchos::rcp(new tpetra::Map(static_cast<Tpetra::global_size_t>(dofs.n_dofs()),
                                            static_cast<std::size_t>(6 * (mine.end - mine.begin)), GO(0), comm));

  const ContactBlocks contacts = contact_blocks(packing, network, dofs, stiffness);
  // 1. Blocks of the contacts this rank owns (the owner of the contact's lower node).
  std::vector<int> slot(n_nodes, -1);
  std::vector<std::size_t> touched;
  std::vector<NodeBlocks> rows;
  std::vector<Matrix6> l_rows;  // L^T rows (6x6 per touched node)
  std::vector<int> degree(n_nodes, 0);
  auto row_of = [&](std::size_t node) -> std::size_t {
    if (slot[node] < 0) {
      slot[node] = static_cast<int>(touched.size());
      touched.push_back(node);
      rows.emplace_back();
      l_rows.push_back(Matrix6::Zero());
    }
    return static_cast<std::size_t>(slot[node]);
  };
  Matrix6 k_local = Matrix6::Zero();
  double stiffness_sum = 0.0;
  for (std::size_t b = 0; b < contacts.blocks.size(); ++b) {
    const std::size_t a = contacts.node_i[b], c = contacts.node_j[b];
    ++degree[a];
    ++degree[c];
    stiffness_sum += contacts.stiffness[b].normal;
    if (owner_of_node(std::min(a, c), n_nodes, n_ranks) != rank) continue;
    const RigidityBlock& g = contacts.blocks[b];
    const Eigen::Vector3d local(contacts.stiffness[b].normal, contacts.stiffness[b].tangential,
                                contacts.stiffness[b].tangential);
    const Eigen::Matrix<double, 3, 12> kg = local.asDiagonal() * g.grains;
    const Matrix3x6 ks = local.asDiagonal() * g.strain;
    const Matrix12 kb = g.grains.transpose() * kg;
    const Matrix12x6 lb = g.grains.transpose() * ks;
    k_local += g.strain.transpose() * ks;
    const std::size_t ra = row_of(a), rc = row_of(c);
    rows[ra].at(a) += kb.block<6, 6>(0, 0);
    rows[ra].at(c) += kb.block<6, 6>(0, 6);
    rows[rc].at(a) += kb.block<6, 6>(6, 0);
    rows[rc].at(c) += kb.block<6, 6>(6, 6);
    l_rows[ra] += lb.block<6, 6>(0, 0);
    l_rows[rc] += lb.block<6, 6>(6, 0);
  }
  // A stiffness scale for the grounded rows: the mean K_N, the same on every rank.
  const double ground_scale = contacts.blocks.empty() ? 1.0 : stiffness_sum / static_cast<double>(contacts.blocks.size());

  // 2. K~: each owned row has at most one block per neighbour from each contributing rank;
  // 12 (1 + degree) entries bound that and fillComplete() compresses the storage.
  Teuchos::Array<std::size_t> allocation(6 * (mine.end - mine.begin));
  for (std::size_t node = mine.begin; node < mine.end; ++node)
    for (int k = 0; k < 6; ++k) allocation[6 * (node - mine.begin) + k] = 12 * (1 + degree[node]);
  system.k_tilde = Teuchos::rcp(new tpetra::CrsMatrix(system.map, allocation()));
  std::vector<GO> columns;
  std::vector<double> values;
  for (std::size_t t = 0; t < touched.size(); ++t) {
    const std::size_t node = touched[t];
    for (int r = 0; r < 6; ++r) {
      const GO row = dofs.dof(node, r);
      if (options.ground && dofs.is_grounded(row)) continue;
      columns.clear();
      values.clear();
      for (std::size_t k = 0; k < rows[t].column_nodes.size(); ++k) {
        for (int s = 0; s < 6; ++s) {
          const GO column = dofs.dof(rows[t].column_nodes[k], s);
          if (options.ground && dofs.is_grounded(column)) continue;
          columns.push_back(column);
          values.push_back(rows[t].blocks[k](r, s));
        }
      }
      system.k_tilde->insertGlobalValues(row, Teuchos::ArrayView<const GO>(columns),
                                         Teuchos::ArrayView<const double>(values));
    }
  }
  if (options.ground && n_nodes > 0 && owner_of_node(dofs.grounded_node, n_nodes, n_ranks) == rank) {
    for (int r = 0; r < 3; ++r) {
      const GO row = dofs.dof(dofs.grounded_node, r);
      system.k_tilde->insertGlobalValues(row, Teuchos::tuple<GO>(row), Teuchos::tuple<double>(ground_scale));
    }
  }
  system.k_tilde->fillComplete();

  // 3. L^T: summed on the owned-plus-touched rows, then exported (added) to the owned rows.
  std::vector<GO> overlap_ids;
  for (std::size_t node = mine.begin; node < mine.end; ++node)
    for (int k = 0; k < 6; ++k) overlap_ids.push_back(dofs.dof(node, k));
  for (std::size_t node : touched)
    if (node < mine.begin || node >= mine.end)
      for (int k = 0; k < 6; ++k) overlap_ids.push_back(dofs.dof(node, k));
  const auto overlap_map = Teuchos::rcp(new tpetra::Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                                                        Teuchos::ArrayView<const GO>(overlap_ids), GO(0), comm));
  tpetra::MultiVector overlap(overlap_map, 6);
  for (std::size_t t = 0; t < touched.size(); ++t)
    for (int r = 0; r < 6; ++r) {
      const GO row = dofs.dof(touched[t], r);
      if (options.ground && dofs.is_grounded(row)) continue;
      for (int s = 0; s < 6; ++s) overlap.sumIntoGlobalValue(row, s, l_rows[t](r, s));
    }
  system.l_transpose = Teuchos::rcp(new tpetra::MultiVector(system.map, 6));
  Tpetra::Export<> exporter(overlap_map, system.map);
  system.l_transpose->doExport(overlap, exporter, Tpetra::ADD);

  // 4. k: summed over all ranks' contacts.
  Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_SUM, 36, k_local.data(), system.k_strain.data());
  return system;
}

}  // namespace granet::network
