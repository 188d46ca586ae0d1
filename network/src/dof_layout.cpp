#include "granet/network/dof_layout.hpp"

#include <algorithm>

#include "granet/core/error.hpp"

namespace granet::network {

std::vector<std::size_t> even_blocks(std::size_t n, int n_ranks) {
  GRANET_ASSERT(n_ranks > 0, "even_blocks: the number of ranks must be positive");
  const std::size_t ranks = static_cast<std::size_t>(n_ranks), base = n / ranks, extra = n % ranks;
  std::vector<std::size_t> first(ranks + 1);
  for (std::size_t r = 0; r <= ranks; ++r) first[r] = r * base + std::min(r, extra);
  return first;
}

DofLayout::DofLayout(std::size_t n_nodes, int dofs_per_node, int rank, int n_ranks,
                     const std::vector<ContactNodes>& contacts)
    : DofLayout(even_blocks(n_nodes, n_ranks), dofs_per_node, rank, contacts) {}

DofLayout::DofLayout(const std::vector<std::size_t>& first_node, int dofs_per_node, int rank,
                     const std::vector<ContactNodes>& contacts)
    : n_nodes_(first_node.empty() ? 0 : first_node.back()),
      dofs_per_node_(dofs_per_node),
      rank_(rank),
      n_ranks_(static_cast<int>(first_node.size()) - 1),
      first_node_(first_node) {
  GRANET_ASSERT(n_ranks_ > 0 && rank >= 0 && rank < n_ranks_, "DofLayout: rank outside [0, n_ranks)");
  GRANET_ASSERT(first_node.front() == 0 && std::is_sorted(first_node.begin(), first_node.end()),
                "DofLayout: the blocks must start at node 0 and ascend");
  GRANET_ASSERT(dofs_per_node > 0, "DofLayout: dofs per node must be positive");
  owned_ = nodes_of_rank(rank);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    GRANET_ASSERT(contacts[c].i < n_nodes_ && contacts[c].j < n_nodes_, "DofLayout: a contact names a node out of range");
    if (!owned_.contains(contacts[c].i) && !owned_.contains(contacts[c].j)) continue;
    touching_contacts_.push_back(c);
    if (owned_.contains(std::min(contacts[c].i, contacts[c].j))) owned_contacts_.push_back(c);
    for (const std::size_t node : {contacts[c].i, contacts[c].j})
      if (!owned_.contains(node)) ghost_nodes_.push_back(node);
  }
  std::sort(ghost_nodes_.begin(), ghost_nodes_.end());
  ghost_nodes_.erase(std::unique(ghost_nodes_.begin(), ghost_nodes_.end()), ghost_nodes_.end());
}

NodeRange DofLayout::nodes_of_rank(int rank) const {
  return {first_node_[static_cast<std::size_t>(rank)], first_node_[static_cast<std::size_t>(rank) + 1]};
}

int DofLayout::owner_of_node(std::size_t node) const {
  // The last rank whose block starts at or before the node (empty blocks skipped).
  const auto after = std::upper_bound(first_node_.begin(), first_node_.end() - 1, node);
  return static_cast<int>(after - first_node_.begin()) - 1;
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

}  // namespace granet::network
