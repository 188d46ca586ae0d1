#pragma once
// The symmetric matrix of the vibration problem, A = S^-1 K~ S^-1 (vibration_network.hpp), as a
// distributed Tpetra matrix: K~ = G^T Kloc G over the spring grains at fixed strain, without
// grounding (the global translations stay in its kernel), grains split over the ranks in
// contiguous blocks of whole grains as for the moduli.
#include <cstddef>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/tpetra_types.hpp"
#include "granet/network/vibration_network.hpp"

namespace granet::network {

struct VibrationSystem {
  VibrationOptions options;
  ContactNetwork springs;               ///< spring_network() of the packing's network
  ElasticDofs dofs;                     ///< grains of A (spring grains), node order
  int dofs_per_grain = 6;
  std::vector<double> scale;            ///< S per unknown (replicated)
  Teuchos::RCP<const tpetra::Map> map;  ///< dofs_per_grain rows per node
  Teuchos::RCP<tpetra::CrsMatrix> matrix;  ///< A, fill-complete
  std::size_t n_grains = 0;             ///< all grains of the packing
  std::size_t n_constraints = 0;        ///< rows of G: 3 per spring contact (frictionless: 1)
  double norm_bound = 0.0;              ///< max absolute row sum of A, >= its largest eigenvalue

  std::size_t n_unknowns() const { return dofs.n_nodes() * static_cast<std::size_t>(dofs_per_grain); }
  long long unknown(std::size_t node, int component) const {
    return static_cast<long long>(node) * dofs_per_grain + component;
  }
};

VibrationSystem assemble_vibration_system(const tpetra::CommPtr& comm, const Packing& packing,
                                          const ContactNetwork& network, const VibrationOptions& options);

}  // namespace granet::network
