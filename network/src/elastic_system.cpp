// Assembly of K~, L^T and k (seed eqs. 9 and A6) as Tpetra objects, over the one layout of
// the unknowns (dof_layout.hpp) and by the one block assembler (block_assembler.hpp).
#include "granet/network/elastic_system.hpp"

#include <string>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "block_assembler.hpp"
#include "granet/core/error.hpp"
#include "contact_blocks.hpp"

namespace granet::network {
namespace {

using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Matrix12x6 = Eigen::Matrix<double, 12, 6>;

/// The grounded translations: the fixed dofs of the assembly.
std::vector<long long> grounded_dofs(const ElasticDofs& dofs, const AssemblyOptions& options) {
  std::vector<long long> fixed;
  if (options.ground && dofs.n_nodes() > 0)
    for (int r = 0; r < 3; ++r) fixed.push_back(dofs.dof(dofs.grounded_node, r));
  return fixed;
}

/// A part's layout follows its home grains; the whole network's is even blocks of nodes.
DofLayout layout_of(const Teuchos::Comm<int>& comm, const ElasticDofs& dofs, const ContactNetwork& network,
                    const std::vector<ContactNodes>& nodes) {
  if (!network.is_part()) return DofLayout(dofs.n_nodes(), 6, comm.getRank(), comm.getSize(), nodes);
  GRANET_REQUIRE(network.part.n_ranks == comm.getSize() && network.part.rank == comm.getRank(),
                 "assembly: the network part was built for rank " + std::to_string(network.part.rank) + " of " +
                     std::to_string(network.part.n_ranks) + ", not for this communicator's rank " +
                     std::to_string(comm.getRank()) + " of " + std::to_string(comm.getSize()));
  DofLayout layout(dofs.first_node_of_rank, 6, comm.getRank(), nodes);
  // The rank owns the nodes of its home grains (their contacts are all here), as
  // number_elastic_dofs numbers them from the part's blocks of the spatial order.
  for (std::size_t node = layout.owned_nodes().begin; node < layout.owned_nodes().end; ++node)
    GRANET_ASSERT(dofs.holds_node(node) && network.is_home(dofs.grain_of(node)), "assembly: a part must be build_network_part's");
  return layout;
}

}  // namespace

ElasticSystem assemble_elastic_system(const tpetra::CommPtr& comm, const Packing& packing,
                                      const ContactNetwork& network, const ContactLawOptions& contact_law,
                                      const AssemblyOptions& options) {
  ElasticSystem system;
  system.dofs = number_elastic_dofs(packing, network);
  system.volume = packing.cell.volume();
  // Of a part, its home grains and counted contacts, summed over the ranks.
  double counts[2] = {static_cast<double>(count_two_coordinated(network, packing.n_grains())), 0.0};
  for (std::size_t c : network.backbone) counts[1] += network.counts(c) ? 1.0 : 0.0;
  sum_over_parts(network, counts, 2);
  system.n_two_coordinated = static_cast<std::size_t>(counts[0]);
  system.n_contacts = static_cast<std::size_t>(counts[1]);
  system.grounded = options.ground;
  const ContactBlocks contacts = contact_blocks(packing, network, system.dofs, contact_law);
  system.layout = layout_of(*comm, system.dofs, network, contacts.nodes);
  BlockAssembler assembler(comm, system.layout, contacts.nodes, grounded_dofs(system.dofs, options));
  system.map = assembler.maps().owned;

  // A stiffness scale for the grounded rows: the mean K_N, the same on every rank (a part's
  // counted contacts, summed over the ranks).
  double stiffness_sums[2] = {0.0, 0.0};
  for (std::size_t b = 0; b < contacts.stiffness.size(); ++b) {
    if (!network.counts(network.backbone[b])) continue;
    stiffness_sums[0] += contacts.stiffness[b].normal;
    stiffness_sums[1] += 1.0;
  }
  sum_over_parts(network, stiffness_sums, 2);
  const double ground_scale = stiffness_sums[1] == 0.0 ? 1.0 : stiffness_sums[0] / stiffness_sums[1];

  // 1. The contacts touching this rank's nodes: their K~ blocks and L^T rows on its own rows;
  // of the contacts it owns, their share of k.
  system.l_transpose = Teuchos::rcp(new tpetra::MultiVector(system.map, 6));
  Matrix6 k_local = Matrix6::Zero();
  assembler.begin_fill();
  {
    auto l_rows = system.l_transpose->getLocalViewHost(Tpetra::Access::ReadWrite);
    const auto& rows = *system.map;
    const int rank = system.layout.rank();
    for (const std::size_t b : system.layout.touching_contacts()) {
      const RigidityBlock& g = contacts.blocks[b];
      const Eigen::Vector3d local(contacts.stiffness[b].normal, contacts.stiffness[b].tangential,
                                  contacts.stiffness[b].tangential);
      const Matrix3x6 ks = local.asDiagonal() * g.strain;
      const Matrix12 kb = g.grains.transpose() * local.asDiagonal() * g.grains;
      const Matrix12x6 lb = g.grains.transpose() * ks;
      if (system.layout.owner_of_contact(contacts.nodes[b]) == rank) k_local += g.strain.transpose() * ks;
      assembler.add(b, kb);
      for (int side = 0; side < 2; ++side) {
        const std::size_t node = side == 0 ? contacts.nodes[b].i : contacts.nodes[b].j;
        if (!system.layout.owns_node(node)) continue;
        for (int r = 0; r < 6; ++r) {
          const long long row = system.dofs.dof(node, r);
          if (assembler.is_fixed(row)) continue;
          const int local_row = rows.getLocalElement(row);
          for (int s = 0; s < 6; ++s) l_rows(local_row, s) += lb(6 * side + r, s);
        }
      }
    }
  }
  // 2. K~ fill-complete.
  assembler.end_fill(ground_scale);
  system.k_tilde = assembler.matrix();

  // 3. k: summed over all ranks' contacts.
  Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_SUM, 36, k_local.data(), system.k_strain.data());
  return system;
}

}  // namespace granet::network
