#pragma once
// The layout of the unknowns over the MPI ranks, one description for every matrix granet
// assembles (K~ of the moduli, A of the modes, G and K of the export). Trilinos-free.
//
//   nodes      0 ........ n0-1 | n0 ........ n1-1 | ...      grains in ElasticDofs order
//   rank           0           |        1         | ...      contiguous blocks of whole nodes:
//                                                            sizes differing by at most one, or
//                                                            the nodes of each rank's home grains
//   dofs       dofs_per_node consecutive unknowns per node (6: u, theta; 3 frictionless: u)
//   rows       each rank assembles its own nodes' rows whole, from every contact touching one
//              of them (a network part holds all of those): nothing is sent, and a row's sum
//              is the same on any number of ranks
//   contacts   owned by one rank, the owner of the contact's lower node, for what counts each
//              contact once (the strain block k, G's rows)
//   ghosts     the other ranks' nodes that contacts touching this rank's nodes couple to:
//              the columns beyond its own
//
// The owned map lists a rank's dofs in node order.
#include <cstddef>
#include <vector>

namespace granet::network {

/// The two nodes of a contact.
struct ContactNodes {
  std::size_t i = 0, j = 0;
};

/// Nodes [begin, end).
struct NodeRange {
  std::size_t begin = 0, end = 0;
  std::size_t size() const { return end - begin; }
  bool contains(std::size_t node) const { return node >= begin && node < end; }
};

/// `n` items over `n_ranks` contiguous blocks of sizes differing by at most one (the first
/// n % n_ranks hold one more): rank r's are [first[r], first[r + 1]), n_ranks + 1 entries.
std::vector<std::size_t> even_blocks(std::size_t n, int n_ranks);

class DofLayout {
public:
  DofLayout() = default;
  /// The layout of `n_nodes` nodes over `n_ranks` ranks, seen from `rank`: which of
  /// `contacts` touch its nodes, which it owns, and which nodes they make its ghosts.
  DofLayout(std::size_t n_nodes, int dofs_per_node, int rank, int n_ranks, const std::vector<ContactNodes>& contacts);
  /// The same with the blocks given: rank r owns nodes [first_node[r], first_node[r + 1]),
  /// first_node ascending from 0 to the number of nodes, one entry more than there are ranks.
  DofLayout(const std::vector<std::size_t>& first_node, int dofs_per_node, int rank,
            const std::vector<ContactNodes>& contacts);

  std::size_t n_nodes() const { return n_nodes_; }
  int dofs_per_node() const { return dofs_per_node_; }
  std::size_t n_dofs() const { return n_nodes_ * static_cast<std::size_t>(dofs_per_node_); }
  int rank() const { return rank_; }
  int n_ranks() const { return n_ranks_; }
  long long dof(std::size_t node, int component) const {
    return static_cast<long long>(node) * dofs_per_node_ + component;
  }

  /// The nodes any rank owns.
  NodeRange nodes_of_rank(int rank) const;
  int owner_of_node(std::size_t node) const;
  /// The ownership rule: a contact is counted (in k, in G's rows) by the owner of its lower node.
  int owner_of_contact(const ContactNodes& contact) const;

  /// This rank's nodes; its contacts and the contacts touching its nodes (indices into the
  /// list given, ascending); its ghost nodes (ascending).
  NodeRange owned_nodes() const { return owned_; }
  const std::vector<std::size_t>& owned_contacts() const { return owned_contacts_; }
  const std::vector<std::size_t>& touching_contacts() const { return touching_contacts_; }
  const std::vector<std::size_t>& ghost_nodes() const { return ghost_nodes_; }
  bool owns_node(std::size_t node) const { return owned_.contains(node); }

  /// Global indices of the owned map.
  std::vector<long long> owned_dofs() const;

private:
  std::size_t n_nodes_ = 0;
  int dofs_per_node_ = 6;
  int rank_ = 0, n_ranks_ = 1;
  std::vector<std::size_t> first_node_;  ///< rank r's nodes start at first_node_[r]
  NodeRange owned_;
  std::vector<std::size_t> owned_contacts_, touching_contacts_, ghost_nodes_;
};

}  // namespace granet::network
