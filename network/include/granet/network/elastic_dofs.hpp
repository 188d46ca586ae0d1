#pragma once
// Numbering of the unknowns of the elastic problem (seed eq. 6): six per backbone grain
// (translation u, rotation theta), grains in a spatially coherent order so that contiguous
// blocks of them, one per MPI rank, are compact. Rattlers carry no stiffness and no unknowns.
#include <cstddef>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"

namespace granet::network {

struct ElasticDofs {
  /// Node -> grain index in the packing, for nodes [first_held_node, first_held_node + size):
  /// every node of the whole network; of a part, only its own nodes (grain_of gives them).
  std::vector<std::size_t> grain_of_node;
  std::size_t first_held_node = 0;
  std::vector<long long> node_of_grain;    ///< grain (of the packing) -> node, or -1 for a rattler
  /// The node whose translations are fixed (grounded) to remove the global translations.
  std::size_t grounded_node = 0;
  /// For a part of the network: rank r owns the nodes of its home grains, nodes
  /// [first_node_of_rank[r], first_node_of_rank[r + 1]) (contiguous: both follow spatial_order).
  /// Empty for the whole network, which any layout may split.
  std::vector<std::size_t> first_node_of_rank;

  /// Nodes of the whole network, on every rank.
  std::size_t n_nodes() const { return first_node_of_rank.empty() ? grain_of_node.size() : first_node_of_rank.back(); }
  std::size_t n_dofs() const { return 6 * n_nodes(); }
  long long dof(std::size_t node, int component) const { return 6 * static_cast<long long>(node) + component; }
  bool is_grounded(long long dof_index) const {
    return dof_index >= dof(grounded_node, 0) && dof_index < dof(grounded_node, 3);
  }
  /// Whether grain_of knows `node`.
  bool holds_node(std::size_t node) const {
    return node >= first_held_node && node - first_held_node < grain_of_node.size();
  }
  std::size_t grain_of(std::size_t node) const { return grain_of_node[node - first_held_node]; }
};

/// The numbering of the whole network (grains in spatial_order), or a part's from its
/// NetworkPart (built with it by build_network_part).
ElasticDofs number_elastic_dofs(const Packing& packing, const ContactNetwork& network);

/// Backbone grains with exactly two backbone contacts: each has one floppy mode (a rigid
/// rotation about the line through its two contact points), which does not couple to strain.
/// Of a part of the network, those among its home grains.
std::size_t count_two_coordinated(const ContactNetwork& network, std::size_t n_grains);

}  // namespace granet::network
