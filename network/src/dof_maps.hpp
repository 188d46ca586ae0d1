#pragma once
// Private to network/: the Tpetra maps of a DofLayout.
#include "granet/network/dof_layout.hpp"
#include "granet/network/tpetra_types.hpp"

namespace granet::network {

struct DofMaps {
  Teuchos::RCP<const tpetra::Map> owned;        ///< this rank's dofs, one-to-one
  Teuchos::RCP<const tpetra::Map> overlapping;  ///< owned dofs, then the ghosts' dofs
  /// overlapping -> owned: with Tpetra::ADD, sums the ghost rows into their owners.
  Teuchos::RCP<const tpetra::Export> to_owned;
};

/// Collective.
DofMaps build_dof_maps(const tpetra::CommPtr& comm, const DofLayout& layout);

}  // namespace granet::network
