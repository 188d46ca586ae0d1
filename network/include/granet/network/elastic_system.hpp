#pragma once
// The stiffness matrix K = G^T Kloc G of seed eq. (A6), split as in eq. (9):
//   K = [ K~   L^T ]      K~ : grains x grains (6 DOFs per backbone grain), distributed
//       [ L    k   ]      L^T: grains x 6 strains, a 6-column MultiVector on K~'s row map
//                         k  : 6 x 6, replicated on every rank
// Unknowns: backbone grains only (rattlers carry no stiffness), numbered by ElasticDofs and
// laid out over the MPI ranks by DofLayout (dof_layout.hpp): contiguous blocks of whole grains,
// each rank's rows of K~ and L^T summed whole from the contacts touching its grains, k from the
// contacts it owns (those of its lower nodes), all-reduced.
#include <Eigen/Core>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/contact_stiffness.hpp"
#include "granet/network/dof_layout.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/rigidity_block.hpp"
#include "granet/network/tpetra_types.hpp"

namespace granet::network {

struct ElasticSystem {
  ElasticDofs dofs;
  DofLayout layout;                             ///< 6 DOFs per backbone grain over the ranks
  Teuchos::RCP<const tpetra::Map> map;          ///< the layout's owned map
  Teuchos::RCP<tpetra::CrsMatrix> k_tilde;      ///< K~, fill-complete
  Teuchos::RCP<tpetra::MultiVector> l_transpose;  ///< L^T, 6 columns
  Matrix6 k_strain = Matrix6::Zero();           ///< k
  double volume = 0.0;                          ///< Omega
  std::size_t n_contacts = 0;                   ///< backbone contacts
  std::size_t n_two_coordinated = 0;            ///< floppy grains, one zero mode each
  bool grounded = true;
};

struct AssemblyOptions {
  /// Fix the three translations of one grain (their rows and columns replaced by the identity
  /// times the mean K_N), which removes the global translations from the kernel of K~ without
  /// changing C.
  bool ground = true;
};

ElasticSystem assemble_elastic_system(const tpetra::CommPtr& comm, const Packing& packing,
                                      const ContactNetwork& network, const ContactLawOptions& contact_law,
                                      const AssemblyOptions& options = {});

}  // namespace granet::network
