// Assembly of A = S^-1 G^T Kloc G S^-1 over the spring grains. Each contact is assembled by
// the rank that owns its lower node; rows of the other node may belong to another rank, and
// Tpetra sums such off-rank entries into their owner at fillComplete().
#include "granet/network/vibration_system.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include <algorithm>

#include "granet/network/contact_stiffness.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/network/rigidity_block.hpp"

namespace granet::network {

VibrationSystem assemble_vibration_system(const tpetra::CommPtr& comm, const Packing& packing,
                                          const ContactNetwork& network, const VibrationOptions& options) {
  using GO = tpetra::GlobalOrdinal;
  VibrationSystem system;
  system.options = options;
  system.springs = spring_network(network, options.springs);
  system.dofs = number_elastic_dofs(packing, system.springs);
  system.dofs_per_grain = dofs_per_grain(options.frictionless);
  system.scale = coordinate_scale(packing, system.dofs, options);
  system.n_grains = packing.n_grains();
  const int per_grain = system.dofs_per_grain;
  const int rows_per_contact = options.frictionless ? 1 : 3;
  system.n_constraints = system.springs.backbone.size() * static_cast<std::size_t>(rows_per_contact);

  const std::size_t n_nodes = system.dofs.n_nodes();
  const int rank = comm->getRank(), n_ranks = comm->getSize();
  std::size_t mine_begin = n_nodes, mine_end = 0;
  for (std::size_t node = 0; node < n_nodes; ++node)
    if (owner_of_node(node, n_nodes, n_ranks) == rank) {
      mine_begin = std::min(mine_begin, node);
      mine_end = node + 1;
    }
  const std::size_t n_mine = mine_end > mine_begin ? mine_end - mine_begin : 0;
  system.map = Teuchos::rcp(new tpetra::Map(static_cast<Tpetra::global_size_t>(system.n_unknowns()),
                                            n_mine * per_grain, GO(0), comm));

  const ContactBlocks contacts = contact_blocks(packing, system.springs, system.dofs, options.stiffness);
  std::vector<int> degree(n_nodes, 0);
  for (std::size_t b = 0; b < contacts.blocks.size(); ++b) {
    ++degree[contacts.node_i[b]];
    ++degree[contacts.node_j[b]];
  }
  // Up to two ranks add a block per neighbour to a row; fillComplete() compresses the storage.
  Teuchos::Array<std::size_t> allocation(n_mine * per_grain);
  for (std::size_t node = mine_begin; node < mine_end; ++node)
    for (int k = 0; k < per_grain; ++k) allocation[(node - mine_begin) * per_grain + k] = 2 * per_grain * (1 + degree[node]);
  system.matrix = Teuchos::rcp(new tpetra::CrsMatrix(system.map, allocation()));

  // Columns of one contact: the grain unknowns of i, then of j (the strain columns are unused).
  std::vector<int> columns_of_block;
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < per_grain; ++k) columns_of_block.push_back(6 * side + k);
  const int width = 2 * per_grain;
  Eigen::MatrixXd g(rows_per_contact, width), block(width, width);
  std::vector<GO> columns(width);
  std::vector<double> values(width);
  for (std::size_t b = 0; b < contacts.blocks.size(); ++b) {
    const std::size_t a = contacts.node_i[b], c = contacts.node_j[b];
    if (owner_of_node(std::min(a, c), n_nodes, n_ranks) != rank) continue;
    for (int k = 0; k < width; ++k) g.col(k) = contacts.blocks[b].grains.block(0, columns_of_block[k], rows_per_contact, 1);
    Eigen::VectorXd local(rows_per_contact);
    local[0] = contacts.stiffness[b].normal;
    if (!options.frictionless) local[1] = local[2] = contacts.stiffness[b].tangential;
    block = g.transpose() * local.asDiagonal() * g;
    for (int k = 0; k < width; ++k) columns[k] = system.unknown(k < per_grain ? a : c, k % per_grain);
    for (int r = 0; r < width; ++r) {
      for (int k = 0; k < width; ++k)
        values[k] = block(r, k) / (system.scale[columns[r]] * system.scale[columns[k]]);
      system.matrix->insertGlobalValues(columns[r], Teuchos::ArrayView<const GO>(columns),
                                        Teuchos::ArrayView<const double>(values));
    }
  }
  system.matrix->fillComplete();

  // Gershgorin: every eigenvalue of A lies below the largest absolute row sum.
  double local_bound = 0.0;
  const auto local_matrix = system.matrix->getLocalMatrixHost();
  for (std::size_t r = 0; r + 1 < local_matrix.graph.row_map.extent(0); ++r) {
    double sum = 0.0;
    for (auto k = local_matrix.graph.row_map(r); k < local_matrix.graph.row_map(r + 1); ++k) sum += std::abs(local_matrix.values(k));
    local_bound = std::max(local_bound, sum);
  }
  Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_MAX, 1, &local_bound, &system.norm_bound);
  return system;
}

}  // namespace granet::network
