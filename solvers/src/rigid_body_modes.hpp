#pragma once
// Private to solvers/. What MueLu's aggregation multigrid needs to know about K~ and cannot
// build itself for 6 unknowns per grain (MueLu 13.2 makes the near-null space only for
// 1-3 dofs per node): the near-null space of the rigid motions and the grain coordinates.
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
#include "granet/core/packing.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/network/tpetra_types.hpp"

namespace granet::solvers::detail {

struct RigidBodyModes {
  Teuchos::RCP<tpetra::MultiVector> null_space;   ///< 6 columns on K~'s row map
  Teuchos::RCP<tpetra::MultiVector> coordinates;  ///< 3 columns on the map of the owned grains
};

/// Collective (builds a map).
RigidBodyModes rigid_body_modes(const Packing& packing, const network::ElasticSystem& system);

}  // namespace granet::solvers::detail
