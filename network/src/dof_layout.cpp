#include "granet/network/dof_layout.hpp"

#include <algorithm>

#include "granet/core/error.hpp"

namespace granet::network {

DofLayout::DofLayout(std::size_t n_nodes, int dofs_per_node, int rank, int n_ranks,
                     const std::vector<ContactNodes>& contacts)
    : n_nodes_(n_nodes), dofs_per_node_(dofs_per_node), rank_(rank), n_ranks_(n_ranks) {
  GRANET_ASSERT(n_ranks > 0 && rank >= 0 && rank < n_ranks, "DofLayout: rank outside [0, n_ranks)");
  GRANET_ASSERT(dofs_per_node > 0, "DofLayout: dofs per node must be positive");
  owned_ = nodes_of_rank(rank);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    GRANET_ASSERT(contacts[c].i < n_nodes && contacts[c].j < n_nodes, "DofLayout: a contact names a node out of range");
    if (!owned_.contains(std::min(contacts[c].i, contacts[c].j))) continue;
    owned_contacts_.push_back(c);
    for (const std::size_t node : {contacts[c].i, contacts[c].j})
      if (!owned_.contains(node)) ghost_nodes_.push_back(node);
  }
  std::sort(ghost_nodes_.begin(), ghost_nodes_.end());
  ghost_nodes_.erase(std::unique(ghost_nodes_.begin(), ghost_nodes_.end()), ghost_nodes_.end());
}

NodeRange DofLayout::nodes_of_rank(int rank) const {
  const std::size_t ranks = static_cast<std::size_t>(n_ranks_), r = static_cast<std::size_t>(rank);
  const std::size_t base = n_nodes_ / ranks, extra = n_nodes_ % ranks;
  const std::size_t begin = r * base + std::min(r, extra);
  return {begin, begin + base + (r < extra ? 1 : 0)};
}

int DofLayout::owner_of_node(std::size_t node) const {
  // The first `extra` ranks hold base + 1 nodes, the others base.
  const std::size_t ranks = static_cast<std::size_t>(n_ranks_);
  const std::size_t base = n_nodes_ / ranks, extra = n_nodes_ % ranks;
  if (node < extra * (base + 1)) return static_cast<int>(node / (base + 1));
  return static_cast<int>(extra + (node - extra * (base + 1)) / base);
}

int DofLayout::owner_of_contact(const ContactNodes& contact) const {
  return owner_of_node(std::min(contact.i, contact.j));
}

std::vector<long long> DofLayout::owned_dofs() const {
  std::vector<long long> ids;
  ids.reserve(owned_.size() * static_cast<std::size_t>(dofs_per_node_));
  for (std::size_t node = owned_.begin; node < owned_.end; ++node)
    for (int k = 0; k < dofs_per_node_; ++k) ids.push_back(dof(node, k));
  return ids;
}

std::vector<long long> DofLayout::overlapping_dofs() const {
  std::vector<long long> ids = owned_dofs();
  for (const std::size_t node : ghost_nodes_)
    for (int k = 0; k < dofs_per_node_; ++k) ids.push_back(dof(node, k));
  return ids;
}

}  // namespace granet::network
