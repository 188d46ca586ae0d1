// Assembly of K~, L^T and k (seed eqs. 9 and A6) as Tpetra objects, over the one layout of
// the unknowns (dof_layout.hpp) and by the one block assembler (block_assembler.hpp).
#include "granet/network/elastic_system.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Export.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "block_assembler.hpp"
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

}  // namespace

ElasticSystem assemble_elastic_system(const tpetra::CommPtr& comm, const Packing& packing,
                                      const ContactNetwork& network, const ContactLawOptions& contact_law,
                                      const AssemblyOptions& options) {
  ElasticSystem system;
  system.dofs = number_elastic_dofs(packing, network);
  system.volume = packing.cell.volume();
  system.n_contacts = network.backbone.size();
  system.n_two_coordinated = count_two_coordinated(network, packing.n_grains());
  system.grounded = options.ground;
  const ContactBlocks contacts = contact_blocks(packing, network, system.dofs, contact_law);
  system.layout = DofLayout(system.dofs.n_nodes(), 6, comm->getRank(), comm->getSize(), contacts.nodes);
  BlockAssembler assembler(comm, system.layout, contacts.nodes, grounded_dofs(system.dofs, options));
  system.map = assembler.maps().owned;

  // A stiffness scale for the grounded rows: the mean K_N, the same on every rank.
  double stiffness_sum = 0.0;
  for (const ContactStiffness& s : contacts.stiffness) stiffness_sum += s.normal;
  const double ground_scale = contacts.blocks.empty() ? 1.0 : stiffness_sum / static_cast<double>(contacts.blocks.size());

  // 1. The contacts this rank owns: their K~ blocks, their L^T rows (on the overlapping rows)
  // and their share of k.
  tpetra::MultiVector l_overlapping(assembler.maps().overlapping, 6);
  Matrix6 k_local = Matrix6::Zero();
  assembler.begin_fill();
  {
    auto l_rows = l_overlapping.getLocalViewHost(Tpetra::Access::ReadWrite);
    const auto& rows = *assembler.maps().overlapping;
    for (const std::size_t b : system.layout.owned_contacts()) {
      const RigidityBlock& g = contacts.blocks[b];
      const Eigen::Vector3d local(contacts.stiffness[b].normal, contacts.stiffness[b].tangential,
                                  contacts.stiffness[b].tangential);
      const Matrix3x6 ks = local.asDiagonal() * g.strain;
      const Matrix12 kb = g.grains.transpose() * local.asDiagonal() * g.grains;
      const Matrix12x6 lb = g.grains.transpose() * ks;
      k_local += g.strain.transpose() * ks;
      assembler.add(b, kb);
      for (int side = 0; side < 2; ++side) {
        const std::size_t node = side == 0 ? contacts.nodes[b].i : contacts.nodes[b].j;
        for (int r = 0; r < 6; ++r) {
          const long long row = system.dofs.dof(node, r);
          if (assembler.is_fixed(row)) continue;
          const int local_row = rows.getLocalElement(row);
          for (int s = 0; s < 6; ++s) l_rows(local_row, s) += lb(6 * side + r, s);
        }
      }
    }
  }
  // 2. K~: the ghost rows summed into their owners, fill-complete.
  assembler.end_fill(ground_scale);
  system.k_tilde = assembler.matrix();

  // 3. L^T: the overlapping rows exported (added) to the owned rows.
  system.l_transpose = Teuchos::rcp(new tpetra::MultiVector(system.map, 6));
  system.l_transpose->doExport(l_overlapping, *assembler.maps().to_owned, Tpetra::ADD);

  // 4. k: summed over all ranks' contacts.
  Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_SUM, 36, k_local.data(), system.k_strain.data());
  return system;
}

}  // namespace granet::network
