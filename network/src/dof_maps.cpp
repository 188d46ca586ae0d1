#include "dof_maps.hpp"

#include <Tpetra_Map.hpp>

#include "granet/core/error.hpp"

namespace granet::network {

DofMaps build_dof_maps(const tpetra::CommPtr& comm, const DofLayout& layout) {
  using GO = tpetra::GlobalOrdinal;
  GRANET_ASSERT(layout.rank() == comm->getRank() && layout.n_ranks() == comm->getSize(),
                 "DofLayout: built for another communicator");
  DofMaps maps;
  const auto n_dofs = static_cast<Tpetra::global_size_t>(layout.n_dofs());
  // Contiguous blocks in rank order: the owned map is Tpetra's contiguous map of that size.
  maps.owned = Teuchos::rcp(new tpetra::Map(n_dofs, layout.owned_nodes().size() * layout.dofs_per_node(), GO(0), comm));
  return maps;
}

}  // namespace granet::network
