// Assembly of A = S^-1 G^T Kloc G S^-1 over the spring grains, over the one layout of the
// unknowns (dof_layout.hpp, 6 or 3 per grain) and by the one block assembler.
#include "granet/network/vibration_system.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include <algorithm>

#include "block_assembler.hpp"
#include "contact_blocks.hpp"
#include "granet/core/error.hpp"

namespace granet::network {
namespace {

/// Gershgorin: every eigenvalue of A lies below the largest absolute row sum.
double max_row_sum(const tpetra::CrsMatrix& a) {
  double local_bound = 0.0, bound = 0.0;
  const auto local_matrix = a.getLocalMatrixHost();
  for (std::size_t r = 0; r + 1 < local_matrix.graph.row_map.extent(0); ++r) {
    double sum = 0.0;
    for (auto k = local_matrix.graph.row_map(r); k < local_matrix.graph.row_map(r + 1); ++k) sum += std::abs(local_matrix.values(k));
    local_bound = std::max(local_bound, sum);
  }
  Teuchos::reduceAll<int, double>(*a.getComm(), Teuchos::REDUCE_MAX, 1, &local_bound, &bound);
  return bound;
}

}  // namespace

VibrationSystem assemble_vibration_system(const tpetra::CommPtr& comm, const Packing& packing,
                                          const ContactNetwork& network, const VibrationOptions& options) {
  // Its layout is even blocks of the nodes, whose contacts only the whole network holds.
  GRANET_ASSERT(network.holds_every_contact(), "assemble_vibration_system: needs the whole network, not a part");
  VibrationSystem system;
  system.options = options;
  system.springs = spring_network(network, options.springs);
  system.dofs = number_elastic_dofs(packing, system.springs);
  system.scale = coordinate_scale(packing, system.dofs, options);
  system.n_grains = packing.n_grains();
  system.cell = packing.cell;
  system.position = packing.position;
  const int per_grain = dofs_per_grain(options.frictionless);
  const int rows_per_contact = options.frictionless ? 1 : 3;
  system.n_constraints = system.springs.backbone.size() * static_cast<std::size_t>(rows_per_contact);

  const ContactBlocks contacts = contact_blocks(packing, system.springs, system.dofs, options.contact_law);
  system.layout = DofLayout(system.dofs.n_nodes(), per_grain, comm->getRank(), comm->getSize(), contacts.nodes);
  BlockAssembler assembler(comm, system.layout, contacts.nodes);
  system.map = assembler.maps().owned;

  // Columns of G kept for one contact: the grain unknowns of i, then of j (frictionless: the
  // translations and the normal row only; the strain columns are not unknowns here).
  std::vector<int> columns_of_block;
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < per_grain; ++k) columns_of_block.push_back(6 * side + k);
  const int width = 2 * per_grain;
  Eigen::MatrixXd g(rows_per_contact, width), block(width, width);
  std::vector<double> scale(width);
  Eigen::VectorXd local(rows_per_contact);
  assembler.begin_fill();
  for (const std::size_t b : system.layout.touching_contacts()) {
    for (int k = 0; k < width; ++k) g.col(k) = contacts.blocks[b].grains.block(0, columns_of_block[k], rows_per_contact, 1);
    local[0] = contacts.stiffness[b].normal;
    if (!options.frictionless) local[1] = local[2] = contacts.stiffness[b].tangential;
    block = g.transpose() * local.asDiagonal() * g;
    for (int k = 0; k < width; ++k)
      scale[k] = system.scale[system.unknown(k < per_grain ? contacts.nodes[b].i : contacts.nodes[b].j, k % per_grain)];
    for (int r = 0; r < width; ++r)
      for (int k = 0; k < width; ++k) block(r, k) /= scale[r] * scale[k];
    assembler.add(b, block);
  }
  assembler.end_fill();
  system.matrix = assembler.matrix();
  system.norm_bound = max_row_sum(*system.matrix);
  return system;
}

}  // namespace granet::network
