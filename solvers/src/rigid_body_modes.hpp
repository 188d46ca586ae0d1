#pragma once
// Private to solvers/. What MueLu's aggregation multigrid needs to know about K~ (the moduli) or
// A (the modes' preconditioner) and cannot build itself for 6 unknowns per grain (MueLu 13.2
// makes the near-null space only for 1-3 dofs per node): the near-null space of the rigid
// motions and the grain coordinates.
//
// Per grain, in granet's units (u in m, theta in rad):
//   translations  u = e_k, theta = 0                      k = 1, 2, 3
//   rotations     u = e_k x (x - c), theta = e_k          k = 1, 2, 3
// A rotation field is not periodic, so no choice of x makes it rigid everywhere in the cell: it
// must be rigid inside each aggregate, and MueLu aggregates each rank's rows separately. So x - c
// is the minimum image of the grain's centre relative to a centre c of the rank's own grains:
// grains in contact across the cell's boundary get neighbouring coordinates, and the one cut
// (at half a cell from c) crosses few aggregates. The grounded translations are zero in every
// vector (their rows are fixed), as are the directions the structural reduction removed.
// With 3 unknowns per grain (frictionless) the near-null space is the translations alone; in
// the coordinates y = S v of the vibration problem each row is scaled by its S.
#include <cstddef>
#include <optional>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/network/dof_layout.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/network/tpetra_types.hpp"

namespace granet::solvers::detail {

struct RigidBodyModes {
  Teuchos::RCP<tpetra::MultiVector> null_space;   ///< 6 columns (3 frictionless) on the matrix's row map
  Teuchos::RCP<tpetra::MultiVector> coordinates;  ///< 3 columns on the map of the owned grains
};

/// Of K~ (6 unknowns per grain, one grain grounded). Collective (builds a map).
RigidBodyModes rigid_body_modes(const Packing& packing, const network::ElasticSystem& system);

/// Of a matrix on `map` with `layout`'s unknowns (6 or 3 per node) over the nodes of `dofs`;
/// `scale` (if not null) multiplies each unknown's row (y = S v). Collective (builds a map).
RigidBodyModes rigid_body_modes(const Cell& cell, const std::vector<Eigen::Vector3d>& position,
                                const network::ElasticDofs& dofs, const network::DofLayout& layout,
                                const Teuchos::RCP<const tpetra::Map>& map, std::optional<std::size_t> grounded_node,
                                const std::vector<double>* scale);

}  // namespace granet::solvers::detail
