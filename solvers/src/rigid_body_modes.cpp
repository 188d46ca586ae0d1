#include "rigid_body_modes.hpp"

#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/Geometry>

namespace granet::solvers::detail {

RigidBodyModes rigid_body_modes(const Packing& packing, const network::ElasticSystem& system) {
  const network::NodeRange owned = system.layout.owned_nodes();
  std::vector<tpetra::GlobalOrdinal> node_ids;
  for (std::size_t node = owned.begin; node < owned.end; ++node) node_ids.push_back(static_cast<tpetra::GlobalOrdinal>(node));
  const auto node_map = Teuchos::rcp(new tpetra::Map(static_cast<Tpetra::global_size_t>(system.dofs.n_nodes()),
                                                     Teuchos::ArrayView<const tpetra::GlobalOrdinal>(node_ids), 0,
                                                     system.map->getComm()));
  RigidBodyModes modes;
  modes.null_space = Teuchos::rcp(new tpetra::MultiVector(system.map, 6));
  modes.coordinates = Teuchos::rcp(new tpetra::MultiVector(node_map, 3));
  if (owned.size() == 0) return modes;
  // The rank's centre: the mean of its grains' minimum images about its first grain.
  const Eigen::Vector3d first = packing.position[system.dofs.grain_of_node[owned.begin]];
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::size_t node = owned.begin; node < owned.end; ++node)
    centre += packing.cell.min_image(packing.position[system.dofs.grain_of_node[node]] - first);
  centre = first + centre / static_cast<double>(owned.size());
  auto z = modes.null_space->getLocalViewHost(Tpetra::Access::OverwriteAll);
  auto xyz = modes.coordinates->getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (std::size_t node = owned.begin; node < owned.end; ++node) {
    const std::size_t local = node - owned.begin, row = 6 * local;
    const Eigen::Vector3d d = packing.cell.min_image(packing.position[system.dofs.grain_of_node[node]] - centre);
    for (int a = 0; a < 3; ++a) xyz(local, a) = centre[a] + d[a];
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < 6; ++k) z(row + r, k) = 0.0;
    const bool grounded = system.grounded && node == system.dofs.grounded_node;
    for (int k = 0; k < 3; ++k) {
      if (!grounded) z(row + k, k) = 1.0;
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(k).cross(d);
      if (!grounded)
        for (int a = 0; a < 3; ++a) z(row + a, 3 + k) = u[a];
      z(row + 3 + k, 3 + k) = 1.0;
    }
  }
  return modes;
}

}  // namespace granet::solvers::detail
