// The one layout of the unknowns (DofLayout, its Tpetra maps) and the one block assembler, on
// 1 and 2 ranks: ownership of grains, dofs and contacts, and graph-once fill-many assembly
// against a dense reference.
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "block_assembler.hpp"  // private to network/
#include "contact_blocks.hpp"   // private to network/
#include "dof_maps.hpp"         // private to network/
#include "granet/network/elastic_dofs.hpp"
#include "lattice_factory.hpp"
#include "tpetra_dense.hpp"

namespace granet::network {
namespace {

/// The contacts' nodes of a small disordered packing (about 200 contacts, 32 nodes).
std::vector<ContactNodes> disordered_contacts(std::size_t& n_nodes) {
  const Packing p = testing::perturbed_fcc(2, 1e-3, 2e-3, 0.01, 0.003, 11);
  const ContactNetwork net = build_contact_network(p);
  const ElasticDofs dofs = number_elastic_dofs(p, net);
  n_nodes = dofs.n_nodes();
  return contact_blocks(p, net, dofs, ContactLawOptions{}).nodes;
}

TEST(DofLayout, EveryNodeHasExactlyOneOwnerAndRanksHoldContiguousBalancedBlocks) {
  for (const std::size_t n_nodes : {0ul, 1ul, 5ul, 17ul, 100ul})
    for (const int n_ranks : {1, 2, 3, 7}) {
      const DofLayout layout(n_nodes, 6, 0, n_ranks, {});
      std::size_t next = 0, smallest = n_nodes, largest = 0;
      for (int r = 0; r < n_ranks; ++r) {
        const NodeRange range = layout.nodes_of_rank(r);
        EXPECT_EQ(range.begin, next) << n_nodes << " nodes, rank " << r << " of " << n_ranks;
        next = range.end;
        smallest = std::min(smallest, range.size());
        largest = std::max(largest, range.size());
        for (std::size_t node = range.begin; node < range.end; ++node) EXPECT_EQ(layout.owner_of_node(node), r);
      }
      EXPECT_EQ(next, n_nodes);
      EXPECT_LE(largest - std::min(smallest, largest), 1u);
    }
}

TEST(DofLayout, EachContactIsOwnedByTheOwnerOfItsLowerNodeOnly) {
  std::size_t n_nodes = 0;
  const std::vector<ContactNodes> contacts = disordered_contacts(n_nodes);
  ASSERT_GT(contacts.size(), 100u);
  const int n_ranks = 3;
  std::vector<int> owners(contacts.size(), 0);
  for (int r = 0; r < n_ranks; ++r) {
    const DofLayout layout(n_nodes, 6, r, n_ranks, contacts);
    for (const std::size_t c : layout.owned_contacts()) {
      ++owners[c];
      EXPECT_EQ(layout.owner_of_node(std::min(contacts[c].i, contacts[c].j)), r);
      EXPECT_EQ(layout.owner_of_contact(contacts[c]), r);
    }
    // The touching contacts are those with a node here, the owned ones among them; the ghosts
    // are exactly the other ranks' nodes that they couple to.
    std::vector<std::size_t> touching;
    std::set<std::size_t> touched_elsewhere;
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      if (!layout.owns_node(contacts[c].i) && !layout.owns_node(contacts[c].j)) continue;
      touching.push_back(c);
      for (const std::size_t node : {contacts[c].i, contacts[c].j})
        if (!layout.owns_node(node)) touched_elsewhere.insert(node);
    }
    EXPECT_EQ(layout.touching_contacts(), touching);
    EXPECT_TRUE(std::includes(touching.begin(), touching.end(), layout.owned_contacts().begin(),
                              layout.owned_contacts().end()));
    EXPECT_EQ(std::vector<std::size_t>(touched_elsewhere.begin(), touched_elsewhere.end()), layout.ghost_nodes());
    if (r < n_ranks - 1) {
      EXPECT_FALSE(layout.ghost_nodes().empty());
    }
  }
  for (std::size_t c = 0; c < contacts.size(); ++c) EXPECT_EQ(owners[c], 1) << "contact " << c;
}

TEST(DofMaps, OwnedMapsPartitionTheDofs) {
  const auto comm = Tpetra::getDefaultComm();
  std::size_t n_nodes = 0;
  const std::vector<ContactNodes> contacts = disordered_contacts(n_nodes);
  for (const int per_node : {6, 3}) {
    const DofLayout layout(n_nodes, per_node, comm->getRank(), comm->getSize(), contacts);
    const DofMaps maps = build_dof_maps(comm, layout);
    EXPECT_TRUE(maps.owned->isOneToOne());
    EXPECT_EQ(maps.owned->getGlobalNumElements(), layout.n_dofs());
    EXPECT_EQ(maps.owned->getMinAllGlobalIndex(), 0);
    EXPECT_EQ(maps.owned->getMaxAllGlobalIndex(), static_cast<long long>(layout.n_dofs()) - 1);
    // Every dof once: the sum of all ranks' owned counts is the total, and no dof is repeated.
    long long mine = static_cast<long long>(maps.owned->getNodeNumElements()), total = 0;
    Teuchos::reduceAll<int, long long>(*comm, Teuchos::REDUCE_SUM, 1, &mine, &total);
    EXPECT_EQ(total, static_cast<long long>(layout.n_dofs()));
    const std::vector<long long> owned = layout.owned_dofs();
    for (std::size_t k = 0; k < owned.size(); ++k) EXPECT_EQ(maps.owned->getGlobalElement(static_cast<int>(k)), owned[k]);
  }
}

/// A deterministic, non-symmetric 2p x 2p block of contact `c` (a transposed or misplaced
/// block would show).
Eigen::MatrixXd block_of(std::size_t c, int width, double seed) {
  Eigen::MatrixXd block(width, width);
  for (int r = 0; r < width; ++r)
    for (int k = 0; k < width; ++k) block(r, k) = std::sin(seed + 0.37 * static_cast<double>(c) + 1.3 * r + 0.71 * k);
  return block;
}

/// The dense reference: every contact's block summed in, fixed rows and columns replaced by
/// `fixed_diagonal` times the identity.
Eigen::MatrixXd dense_reference(const DofLayout& layout, const std::vector<ContactNodes>& contacts, double seed,
                                const std::vector<long long>& fixed, double fixed_diagonal) {
  const int p = layout.dofs_per_node(), width = 2 * p;
  const long n = static_cast<long>(layout.n_dofs());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Eigen::MatrixXd block = block_of(c, width, seed);
    for (int r = 0; r < width; ++r)
      for (int k = 0; k < width; ++k)
        a(layout.dof(r < p ? contacts[c].i : contacts[c].j, r % p), layout.dof(k < p ? contacts[c].i : contacts[c].j, k % p)) +=
            block(r, k);
  }
  for (const long long dof : fixed) {
    a.row(dof).setZero();
    a.col(dof).setZero();
    a(dof, dof) = fixed_diagonal;
  }
  return a;
}

void fill(BlockAssembler& assembler, double seed, double factor, double fixed_diagonal) {
  const int width = 2 * assembler.layout().dofs_per_node();
  assembler.begin_fill();
  for (const std::size_t c : assembler.layout().touching_contacts()) assembler.add(c, factor * block_of(c, width, seed));
  assembler.end_fill(fixed_diagonal);
}

TEST(BlockAssembler, MatchesTheDenseSumOfAllContactBlocksWithFixedDofsOnTheirDiagonal) {
  const auto comm = Tpetra::getDefaultComm();
  std::size_t n_nodes = 0;
  const std::vector<ContactNodes> contacts = disordered_contacts(n_nodes);
  for (const int per_node : {6, 3}) {
    const DofLayout layout(n_nodes, per_node, comm->getRank(), comm->getSize(), contacts);
    // Fixed: node 5's translations, and one dof of the last node (on 2 ranks, rank 1's).
    const std::vector<long long> fixed = {layout.dof(5, 0), layout.dof(5, 1), layout.dof(5, 2), layout.dof(n_nodes - 1, 1)};
    BlockAssembler assembler(comm, layout, contacts, fixed);
    fill(assembler, 0.5, 1.0, 7.0);
    const long n = static_cast<long>(layout.n_dofs());
    const Eigen::MatrixXd reference = dense_reference(layout, contacts, 0.5, fixed, 7.0);
    EXPECT_LT((testing::to_dense(*assembler.matrix(), n, n) - reference).cwiseAbs().maxCoeff(), 1e-13 * reference.norm());
    EXPECT_TRUE(assembler.matrix()->isFillComplete());
    EXPECT_TRUE(assembler.matrix()->getRowMap()->isSameAs(*assembler.maps().owned));
  }
}

TEST(BlockAssembler, ARefillGivesWhatAFreshAssemblyGivesAndScaledValuesTheScaledMatrix) {
  const auto comm = Tpetra::getDefaultComm();
  std::size_t n_nodes = 0;
  const std::vector<ContactNodes> contacts = disordered_contacts(n_nodes);
  const DofLayout layout(n_nodes, 6, comm->getRank(), comm->getSize(), contacts);
  const std::vector<long long> fixed = {layout.dof(0, 0), layout.dof(0, 1), layout.dof(0, 2)};
  const long n = static_cast<long>(layout.n_dofs());
  BlockAssembler reused(comm, layout, contacts, fixed);
  const auto* matrix = reused.matrix().get();
  fill(reused, 0.5, 1.0, 7.0);
  fill(reused, 2.0, 1.0, 3.0);  // new values into the same graph
  BlockAssembler fresh(comm, layout, contacts, fixed);
  fill(fresh, 2.0, 1.0, 3.0);
  const Eigen::MatrixXd refilled = testing::to_dense(*reused.matrix(), n, n);
  const Eigen::MatrixXd fresh_matrix = testing::to_dense(*fresh.matrix(), n, n);
  ASSERT_GT(fresh_matrix.norm(), 1.0);
  // The same sums in the same order: equal to the last bit.
  EXPECT_EQ((refilled - fresh_matrix).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(reused.matrix().get(), matrix);  // the same object, filled again
  EXPECT_EQ(reused.matrix()->getGlobalNumEntries(), fresh.matrix()->getGlobalNumEntries());
  fill(reused, 2.0, 2.5, 2.5 * 3.0);
  EXPECT_LT((testing::to_dense(*reused.matrix(), n, n) - 2.5 * fresh_matrix).cwiseAbs().maxCoeff(), 1e-15 * fresh_matrix.norm());
}

}  // namespace
}  // namespace granet::network
