#pragma once
// The stiffness matrix K = G^T Kloc G of seed eq. (A6), split as in eq. (9):
//   K = [ K~   L^T ]      K~ : grains x grains (6 DOFs per backbone grain), distributed
//       [ L    k   ]      L^T: grains x 6 strains, a 6-column MultiVector on K~'s row map
//                         k  : 6 x 6, replicated on every rank
// Unknowns: backbone grains only (rattlers carry no stiffness), numbered by ElasticDofs and
// split into contiguous blocks of whole grains, one block per MPI rank. Each contact is
// assembled by one rank, the owner of its lower node; Tpetra sums the rows it sends to others.
#include <Eigen/Core>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/contact_stiffness.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/rigidity_block.hpp"
#include "granet/network/tpetra_types.hpp"

namespace granet::network {

struct ElasticSystem {
  ElasticDofs dofs;
  Teuchos::RCP<const tpetra::Map> map;          ///< 6 DOFs per backbone grain
  Teuchos::RCP<tpetra::CrsMatrix> k_tilde;      ///< K~, fill-complete
  Teuchos::RCP<tpetra::MultiVector> l_transpose;  ///< L^T, 6 columns
  Matrix6 k_strain = Matrix6::Zero();           ///< k
  double volume = 0.0;                          ///< Omega
  std::size_t n_contacts = 0;                   ///< backbone contacts
  std::size_t n_two_coordinated = 0;            ///< floppy grains, one zero mode each
  bool grounded = true;
};

struct AssemblyOptions {
  /// Fix the three translations of one grain (replaced by unit-scaled identity rows), which
  /// removes the global translations from the kernel of K~ without changing C.
  bool ground = true;
};

/// Per-contact data shared by the assemblers: the rigidity block and local stiffness of every
/// backbone contact, and the contact's two nodes.
struct ContactBlocks {
  std::vector<RigidityBlock> blocks;
  std::vector<ContactStiffness> stiffness;
  std::vector<std::size_t> node_i, node_j;
};

ContactBlocks contact_blocks(const Packing& packing, const ContactNetwork& network, const ElasticDofs& dofs,
                             const StiffnessOptions& stiffness);

/// The MPI rank that owns a node when `n_nodes` nodes are split over `n_ranks` ranks.
int owner_of_node(std::size_t node, std::size_t n_nodes, int n_ranks);

ElasticSystem assemble_elastic_system(const tpetra::CommPtr& comm, const Packing& packing,
                                      const ContactNetwork& network, const StiffnessOptions& stiffness,
                                      const AssemblyOptions& options = {});

}  // namespace granet::network
