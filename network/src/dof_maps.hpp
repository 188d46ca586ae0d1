#pragma once
// Private to network/: the Tpetra maps of a DofLayout.
#include "granet/network/dof_layout.hpp"
#include "granet/network/tpetra_types.hpp"

namespace granet::network {

struct DofMaps {
  Teuchos::RCP<const tpetra::Map> owned;  ///< this rank's dofs, one-to-one
};

/// Collective.
DofMaps build_dof_maps(const tpetra::CommPtr& comm, const DofLayout& layout);

}  // namespace granet::network
