// A rank's part of the contact network (network_part.hpp, grain_partition.hpp), against the
// whole network: run on one rank and on two (ctest runs both).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/core/replicate.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/grain_partition.hpp"
#include "granet/network/network_part.hpp"
#include "granet/network/physical_checks.hpp"
#include "granet/network/state_summary.hpp"
#include "lattice_factory.hpp"
#include "world.hpp"

namespace granet::network {
namespace {

using testing::world_rank;
using testing::world_size;

/// A random polydisperse gas, loose enough (z about 3) to leave rattlers and dangling chains.
Packing loose_gas(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing p;
  p.cell = Cell::orthogonal(8, 9, 10);
  for (int k = 0; k < 600; ++k) p.add_grain(k, Eigen::Vector3d(8 * u(rng), 9 * u(rng), 10 * u(rng)), 0.75 + 0.15 * u(rng));
  return p;
}

/// Contacts named by their grains only, as the peel sees them.
std::vector<Contact> edges(const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  std::vector<Contact> contacts;
  for (const auto& [i, j] : pairs) {
    Contact c;
    c.i = i;
    c.j = j;
    contacts.push_back(c);
  }
  return contacts;
}

std::vector<Contact> part_of(const std::vector<Contact>& contacts, const std::vector<bool>& home) {
  std::vector<Contact> part;
  for (const Contact& c : contacts)
    if (home[c.i] || home[c.j]) part.push_back(c);
  return part;
}

TEST(GrainPartition, BlocksOfTheSpatialOrderCoverEveryGrainOnce) {
  const Packing p = loose_gas(1);
  const auto order = spatial_order(p);
  ASSERT_EQ(order.size(), p.n_grains());
  std::vector<int> owners(p.n_grains(), 0);
  for (int r = 0; r < 3; ++r) {
    const auto home = home_grains(order, r, 3);
    EXPECT_EQ(std::count(home.begin(), home.end(), true), 200);
    for (std::size_t k = 0; k < home.size(); ++k) owners[k] += home[k] ? 1 : 0;
  }
  EXPECT_TRUE(std::all_of(owners.begin(), owners.end(), [](int o) { return o == 1; }));
  // The backbone's node order is this order without the rattlers.
  const ContactNetwork net = build_contact_network(p);
  const ElasticDofs dofs = number_elastic_dofs(p, net);
  std::vector<std::size_t> backbone;
  for (std::size_t k : order)
    if (!net.is_rattler[k]) backbone.push_back(k);
  EXPECT_EQ(dofs.grain_of_node, backbone);
  // Slabs: with bins a quarter of the cell wide in x, the first third of the grains in this
  // order lie in the first half of x.
  const auto first = home_grains(order, 0, 3);
  for (std::size_t k = 0; k < p.n_grains(); ++k) {
    if (first[k]) {
      EXPECT_LT(p.cell.to_fractional(p.position[k])[0], 0.5);
    }
  }
}

TEST(NetworkPart, EachRankFindsTheContactsOfItsGrainsAndTogetherAll) {
  const Packing p = loose_gas(2);
  const auto whole = find_contacts(p);
  const auto home = home_grains(spatial_order(p), world_rank(), world_size());
  const auto part = find_contacts(p, &home);
  const auto expected = part_of(whole, home);
  ASSERT_EQ(part.size(), expected.size());
  for (std::size_t c = 0; c < part.size(); ++c) {
    EXPECT_EQ(part[c].i, expected[c].i);
    EXPECT_EQ(part[c].j, expected[c].j);
    EXPECT_EQ(part[c].image, expected[c].image);
    EXPECT_EQ(part[c].overlap, expected[c].overlap);
  }
  // Counted by the home rank of the lower grain, every contact once over the ranks.
  unsigned long long counted = 0, total = 0;
  for (const Contact& c : part) counted += home[c.i] ? 1 : 0;
  MPI_Allreduce(&counted, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, whole.size());
}

TEST(NetworkPart, RattlersAreThoseOfTheWholePeel) {
  for (unsigned seed : {3u, 4u}) {
    const Packing p = loose_gas(seed);
    const auto whole = find_contacts(p);
    const auto expected = find_rattlers(p.n_grains(), whole);
    const auto n_expected = std::count(expected.begin(), expected.end(), true);
    // Not a trivial case: many rattlers, and a backbone.
    ASSERT_GT(n_expected, 60);
    ASSERT_LT(n_expected, 540);
    // Slabs, and grains dealt out in turn (every contact crossing ranks on two ranks).
    std::vector<bool> dealt(p.n_grains());
    for (std::size_t k = 0; k < dealt.size(); ++k) dealt[k] = static_cast<int>(k % static_cast<std::size_t>(world_size())) == world_rank();
    for (const auto& home : {home_grains(spatial_order(p), world_rank(), world_size()), dealt}) {
      EXPECT_EQ(find_rattlers(MPI_COMM_WORLD, home, find_contacts(p, &home)), expected) << "seed " << seed;
    }
  }
}

TEST(NetworkPart, ADanglingChainAcrossRanksIsPeeledToItsEnd) {
  // Triangle 0-1-2, the chain 2-3-...-20 hanging from it, the ring 21-...-30 and grain 31 alone;
  // dealt out in turn, the chain's grains alternate between the ranks and peel one a round.
  std::vector<std::pair<std::size_t, std::size_t>> pairs{{0, 1}, {1, 2}, {0, 2}};
  for (std::size_t k = 2; k < 20; ++k) pairs.emplace_back(k, k + 1);
  for (std::size_t k = 21; k < 30; ++k) pairs.emplace_back(k, k + 1);
  pairs.emplace_back(21, 30);
  const auto contacts = edges(pairs);
  std::vector<bool> expected(32, false);
  for (std::size_t k = 3; k <= 20; ++k) expected[k] = true;
  expected[31] = true;
  ASSERT_EQ(find_rattlers(32, contacts), expected);
  std::vector<bool> home(32);
  for (std::size_t k = 0; k < 32; ++k) home[k] = static_cast<int>(k % static_cast<std::size_t>(world_size())) == world_rank();
  EXPECT_EQ(find_rattlers(MPI_COMM_WORLD, home, part_of(contacts, home)), expected);
}

/// A stored frictional packing (rattlers, two-coordinated grains, stored tangential forces),
/// replicated 2x2x2 so that each rank's slab is several grains thick.
Packing stored_packing() {
  Packing cell = read_granet_hdf5_state(std::string(GRANET_REGRESSION_DIR) + "/packings/dlo_100_frictional.h5").packing;
  return replicate(cell, {2, 2, 2});
}

void expect_close(double part, double whole, const char* what) {
  if (std::isnan(whole)) {
    EXPECT_TRUE(std::isnan(part)) << what;
    return;
  }
  EXPECT_NEAR(part, whole, 1e-12 * std::max(1.0, std::abs(whole))) << what;
}

TEST(NetworkPart, HoldsTheContactsOfItsGrainsWithTheirForces) {
  const Packing p = stored_packing();
  ASSERT_TRUE(p.has_contacts);
  const ContactNetwork whole = build_contact_network(p);
  const ContactNetwork part = build_network_part(MPI_COMM_WORLD, p);
  EXPECT_EQ(part.is_rattler, whole.is_rattler);
  EXPECT_EQ(part.n_rattlers, whole.n_rattlers);
  EXPECT_GT(whole.n_rattlers, 0u);
  EXPECT_EQ(part.n_stale_stored_contacts, whole.n_stale_stored_contacts);
  // Each contact of the part is the whole network's, with its forces, bit for bit.
  std::size_t w = 0, n_tangential = 0;
  for (std::size_t c = 0; c < part.contacts.size(); ++c) {
    while (w < whole.contacts.size() && (whole.contacts[w].i != part.contacts[c].i || whole.contacts[w].j != part.contacts[c].j)) ++w;
    ASSERT_LT(w, whole.contacts.size());
    EXPECT_EQ(part.normal_force[c], whole.normal_force[w]);
    EXPECT_EQ(part.tangential_force[c], whole.tangential_force[w]);
    n_tangential += part.tangential_force[c].norm() > 0.0 ? 1 : 0;
  }
  EXPECT_GT(n_tangential, part.contacts.size() / 2);
  // The backbone: the part's contacts between non-rattlers.
  std::size_t backbone = 0;
  for (std::size_t c = 0; c < part.contacts.size(); ++c)
    backbone += !whole.is_rattler[part.contacts[c].i] && !whole.is_rattler[part.contacts[c].j] ? 1 : 0;
  EXPECT_EQ(part.backbone.size(), backbone);
}

TEST(NetworkPart, SummaryAndChecksAreTheWholeNetworks) {
  Packing p = stored_packing();
  // Velocities, for the kinetic ratio.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1e-6);
  for (std::size_t k = 0; k < p.n_grains(); ++k) {
    p.velocity[k] = Eigen::Vector3d(g(rng), g(rng), g(rng));
    p.angular_velocity[k] = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 1e3;
  }
  const ContactNetwork whole = build_contact_network(p);
  const ContactNetwork part = build_network_part(MPI_COMM_WORLD, p);
  const StateSummary a = summarize(p, part), b = summarize(p, whole);
  EXPECT_EQ(a.n_geometric_contacts, b.n_geometric_contacts);
  EXPECT_EQ(a.n_backbone_contacts, b.n_backbone_contacts);
  EXPECT_EQ(a.n_rattlers, b.n_rattlers);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      expect_close(a.stress(r, c), b.stress(r, c), "stress");
      expect_close(a.normal_stress(r, c), b.normal_stress(r, c), "normal stress");
      expect_close(a.fabric(r, c), b.fabric(r, c), "fabric");
    }
  EXPECT_GT(b.pressure, 0.0);
  expect_close(a.coordination, b.coordination, "z");
  expect_close(a.backbone_coordination, b.backbone_coordination, "z*");
  expect_close(a.c2, b.c2, "c2");
  expect_close(a.f2, b.f2, "f2");
  EXPECT_GT(std::abs(b.f2), 1e-4);
  expect_close(a.mean_normal_force, b.mean_normal_force, "<F_N>");
  expect_close(a.mean_overlap, b.mean_overlap, "<h>");
  expect_close(a.force_imbalance, b.force_imbalance, "force imbalance");
  expect_close(a.torque_imbalance, b.torque_imbalance, "torque imbalance");
  expect_close(a.kinetic_ratio, b.kinetic_ratio, "kinetic ratio");
  EXPECT_GT(b.force_imbalance, 0.0);
  EXPECT_GT(b.kinetic_ratio, 0.0);
  const auto checks_of_part = check_physics(p, part, a, {}), checks_of_whole = check_physics(p, whole, b, {});
  ASSERT_EQ(checks_of_part.size(), checks_of_whole.size());
  for (std::size_t k = 0; k < checks_of_part.size(); ++k) {
    EXPECT_EQ(checks_of_part[k].name, checks_of_whole[k].name);
    EXPECT_EQ(checks_of_part[k].passed, checks_of_whole[k].passed) << checks_of_whole[k].name;
    expect_close(checks_of_part[k].value, checks_of_whole[k].value, checks_of_whole[k].name.c_str());
  }
  // Without stored tangential forces, the force check is the Coulomb bound's.
  p.contacts.clear();
  p.has_contacts = false;
  const ContactNetwork bare_whole = build_contact_network(p), bare_part = build_network_part(MPI_COMM_WORLD, p);
  const auto bare_a = check_physics(p, bare_part, summarize(p, bare_part), {});
  const auto bare_b = check_physics(p, bare_whole, summarize(p, bare_whole), {});
  ASSERT_EQ(bare_a.size(), bare_b.size());
  for (std::size_t k = 0; k < bare_a.size(); ++k) expect_close(bare_a[k].value, bare_b[k].value, bare_b[k].name.c_str());
}

TEST(NetworkPart, ReadWithOnlyItsStoredContactsItIsThePartOfTheWholeRead) {
  const std::string path = testing::scratch_path("stored_part.h5");
  write_granet_hdf5(path, stored_packing());
  const Packing whole_read = read_packing(path).packing;
  ReadOptions own;
  own.keep_contacts_of = stored_contacts_of_part(MPI_COMM_WORLD);
  const Packing part_read = read_packing(path, own).packing;
  if (world_size() > 1) {
    EXPECT_EQ(part_read.contacts_kept_for, home_grains(spatial_order(whole_read), world_rank(), world_size()));
    EXPECT_LT(part_read.contacts.size(), whole_read.contacts.size());
  } else {
    EXPECT_TRUE(part_read.holds_every_stored_contact());  // one rank's part is the whole
  }
  const ContactNetwork expected = build_network_part(MPI_COMM_WORLD, whole_read);
  const ContactNetwork part = build_network_part(MPI_COMM_WORLD, part_read);
  ASSERT_EQ(part.contacts.size(), expected.contacts.size());
  for (std::size_t c = 0; c < part.contacts.size(); ++c) {
    EXPECT_EQ(part.contacts[c].i, expected.contacts[c].i);
    EXPECT_EQ(part.contacts[c].j, expected.contacts[c].j);
    EXPECT_EQ(part.normal_force[c], expected.normal_force[c]);
    EXPECT_EQ(part.tangential_force[c], expected.tangential_force[c]);
  }
  EXPECT_EQ(part.is_rattler, expected.is_rattler);
  EXPECT_EQ(part.n_stale_stored_contacts, expected.n_stale_stored_contacts);
  // The whole network cannot be built from a part of the stored contacts (on two ranks).
  if (world_size() > 1) {
    EXPECT_THROW(build_contact_network(part_read), InputError);
  }
}

TEST(NetworkPart, AnotherPartsStoredContactsFailEveryRank) {
  // Each rank reads the stored contacts of the next rank's grains (on one rank, of none): the
  // forces of its own contacts would be lost, and every rank must say so.
  const std::string path = testing::scratch_path("other_part.h5");
  write_granet_hdf5(path, stored_packing());
  ReadOptions other;
  other.keep_contacts_of = [](const Packing& grains) {
    if (world_size() == 1) return std::vector<bool>(grains.n_grains(), false);
    return home_grains(spatial_order(grains), (world_rank() + 1) % world_size(), world_size());
  };
  const Packing read = read_packing(path, other).packing;
  EXPECT_THROW(build_network_part(MPI_COMM_WORLD, read), InputError);
}

TEST(NetworkPart, AContactOutsideTheRanksGrainsFailsEveryRank) {
  // Rank 0 passes a contact of two grains it does not hold; the other ranks' parts are sound,
  // and they must fail too rather than wait for rank 0 in the exchange.
  std::vector<bool> home(4, false);
  home[world_rank() == 0 ? 0 : 1] = true;
  const auto contacts = world_rank() == 0 ? edges({{2, 3}}) : edges({{0, 1}});
  EXPECT_THROW(find_rattlers(MPI_COMM_WORLD, home, contacts), InputError);
}

}  // namespace
}  // namespace granet::network
