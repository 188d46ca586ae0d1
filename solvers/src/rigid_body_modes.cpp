#include "rigid_body_modes.hpp"

#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/Geometry>

#include "granet/core/error.hpp"

namespace granet::solvers::detail {

RigidBodyModes rigid_body_modes(const Packing& packing, const network::ElasticSystem& system) {
  return rigid_body_modes(packing.cell, packing.position, system.dofs, system.layout, system.map,
                          system.grounded ? std::optional<std::size_t>(system.dofs.grounded_node) : std::nullopt, nullptr);
}

RigidBodyModes rigid_body_modes(const Cell& cell, const std::vector<Eigen::Vector3d>& position,
                                const network::ElasticDofs& dofs, const network::DofLayout& layout,
                                const Teuchos::RCP<const tpetra::Map>& map, std::optional<std::size_t> grounded_node,
                                const std::vector<double>* scale) {
  const int per_node = layout.dofs_per_node();
  GRANET_ASSERT(per_node == 6 || per_node == 3, "rigid-body modes: 6 or 3 unknowns per grain, not " + std::to_string(per_node));
  const network::NodeRange owned = layout.owned_nodes();
  std::vector<tpetra::GlobalOrdinal> node_ids;
  for (std::size_t node = owned.begin; node < owned.end; ++node) node_ids.push_back(static_cast<tpetra::GlobalOrdinal>(node));
  const auto node_map = Teuchos::rcp(new tpetra::Map(static_cast<Tpetra::global_size_t>(dofs.n_nodes()),
                                                     Teuchos::ArrayView<const tpetra::GlobalOrdinal>(node_ids), 0,
                                                     map->getComm()));
  RigidBodyModes modes;
  modes.null_space = Teuchos::rcp(new tpetra::MultiVector(map, static_cast<std::size_t>(per_node)));
  modes.coordinates = Teuchos::rcp(new tpetra::MultiVector(node_map, 3));
  if (owned.size() == 0) return modes;
  // The rank's centre: the mean of its grains' minimum images about its first grain.
  const Eigen::Vector3d first = position[dofs.grain_of(owned.begin)];
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::size_t node = owned.begin; node < owned.end; ++node)
    centre += cell.min_image(position[dofs.grain_of(node)] - first);
  centre = first + centre / static_cast<double>(owned.size());
  auto z = modes.null_space->getLocalViewHost(Tpetra::Access::OverwriteAll);
  auto xyz = modes.coordinates->getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (std::size_t node = owned.begin; node < owned.end; ++node) {
    const std::size_t local = node - owned.begin, row = static_cast<std::size_t>(per_node) * local;
    const Eigen::Vector3d d = cell.min_image(position[dofs.grain_of(node)] - centre);
    for (int a = 0; a < 3; ++a) xyz(local, a) = centre[a] + d[a];
    for (int r = 0; r < per_node; ++r)
      for (int k = 0; k < per_node; ++k) z(row + r, k) = 0.0;
    const bool grounded = grounded_node && node == *grounded_node;
    for (int k = 0; k < 3; ++k) {
      if (!grounded) z(row + k, k) = 1.0;
      if (per_node == 3) continue;
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(k).cross(d);
      if (!grounded)
        for (int a = 0; a < 3; ++a) z(row + a, 3 + k) = u[a];
      z(row + 3 + k, 3 + k) = 1.0;
    }
    if (scale)
      for (int r = 0; r < per_node; ++r) {
        const double s = (*scale)[static_cast<std::size_t>(layout.dof(node, r))];
        for (int k = 0; k < per_node; ++k) z(row + r, k) *= s;
      }
  }
  return modes;
}

}  // namespace granet::solvers::detail
