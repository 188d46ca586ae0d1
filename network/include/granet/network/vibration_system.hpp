#pragma once
// The symmetric matrix of the vibration problem, A = S^-1 K~ S^-1 (vibration_network.hpp), as a
// distributed Tpetra matrix: K~ = G^T Kloc G over the spring grains at fixed strain, without
// grounding (the global translations stay in its kernel), laid out over the ranks by DofLayout
// (dof_layout.hpp) as for the moduli, with 6 unknowns per grain (3 when frictionless).
#include <cstddef>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/dof_layout.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/tpetra_types.hpp"
#include "granet/network/vibration_network.hpp"

namespace granet::network {

struct VibrationSystem {
  VibrationOptions options;
  ContactNetwork springs;               ///< spring_network() of the packing's network
  ElasticDofs dofs;                     ///< grains of A (spring grains), node order
  DofLayout layout;                     ///< dofs_per_grain() unknowns per node over the ranks
  std::vector<double> scale;            ///< S per unknown (replicated)
  Teuchos::RCP<const tpetra::Map> map;  ///< the layout's owned map
  Teuchos::RCP<tpetra::CrsMatrix> matrix;  ///< A, fill-complete
  std::size_t n_grains = 0;             ///< all grains of the packing
  Cell cell;                            ///< the packing's cell and grain centres (replicated):
  std::vector<Eigen::Vector3d> position;  ///< the multigrid preconditioner's rigid-body modes
  std::size_t n_constraints = 0;        ///< rows of G: 3 per spring contact (frictionless: 1)
  double norm_bound = 0.0;              ///< max absolute row sum of A, >= its largest eigenvalue

  int dofs_per_grain() const { return layout.dofs_per_node(); }
  std::size_t n_unknowns() const { return layout.n_dofs(); }
  long long unknown(std::size_t node, int component) const { return layout.dof(node, component); }
};

VibrationSystem assemble_vibration_system(const tpetra::CommPtr& comm, const Packing& packing,
                                          const ContactNetwork& network, const VibrationOptions& options);

}  // namespace granet::network
