#pragma once
// The rigidity matrix G (3 Nc x (6 N' + 6)), the local stiffness Kloc (3 Nc x 3 Nc, diagonal
// in each contact's frame, eq. A2) and K = G^T Kloc G (eq. A6) as distributed Tpetra matrices,
// for export to other solvers and for checking the direct assembly. Columns: the 6 DOFs of each
// backbone grain (ElasticDofs order), then the six Voigt strains. No grounding.
#include <string>

#include "granet/network/elastic_system.hpp"

namespace granet::network {

struct RigidityMatrices {
  ElasticDofs dofs;
  Teuchos::RCP<const tpetra::Map> contact_map;  ///< 3 rows per backbone contact
  Teuchos::RCP<const tpetra::Map> dof_map;      ///< grain DOFs, then 6 strains (on rank 0)
  Teuchos::RCP<tpetra::CrsMatrix> rigidity;     ///< G
  Teuchos::RCP<tpetra::CrsMatrix> local_stiffness;  ///< Kloc
  Teuchos::RCP<tpetra::CrsMatrix> stiffness;    ///< K = G^T Kloc G, by sparse matrix products
};

RigidityMatrices build_rigidity_matrices(const tpetra::CommPtr& comm, const Packing& packing,
                                         const ContactNetwork& network, const ContactLawOptions& contact_law);

/// Writes G.mtx, Kloc.mtx, K.mtx (MatrixMarket, Tpetra's writer) and dofs.txt (what each
/// column is) into `directory`, creating it. Collective.
void write_matrices(const std::string& directory, const RigidityMatrices& matrices, const Packing& packing);

}  // namespace granet::network
