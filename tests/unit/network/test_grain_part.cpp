// A rank's grains read in parts (grain_part.hpp) against the whole read: the same home grains
// as the whole packing's spatial order, every grain a home grain can touch held, the halo
// exchange, and bad rows failing every rank. Run on one rank and on two (ctest runs both).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/core/replicate.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/dof_layout.hpp"
#include "granet/network/grain_part.hpp"
#include "granet/network/grain_partition.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/network_part.hpp"
#include "granet/network/physical_checks.hpp"
#include "granet/network/state_summary.hpp"
#include "granet/core/grain_inertia.hpp"
#include "lattice_factory.hpp"
#include "world.hpp"

namespace granet::network {
namespace {

using testing::world_rank;
using testing::world_size;

/// 2400 grains with stored contacts; two of them stored outside the cell, one with a velocity.
Packing stored_packing() {
  Packing cell = read_granet_hdf5_state(std::string(GRANET_REGRESSION_DIR) + "/packings/dlo_100_frictional.h5").packing;
  Packing p = replicate(cell, {6, 2, 2});
  p.position[5] += p.cell.h() * Eigen::Vector3d(1, 0, 0);
  p.position[609] -= p.cell.h() * Eigen::Vector3d(0, 2, 1);
  p.velocity[17] = Eigen::Vector3d(0.5, -0.25, 2.0);
  return p;
}

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

/// The message of the whole read of `path`, which must fail, after the path (each rank reads
/// its own copy of the file, and the lowest failing rank speaks for all).
std::string whole_read_error(const std::string& path) {
  try {
    read_packing(path);
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path, 0), 0u) << message;
    return message.substr(path.size());
  }
  ADD_FAILURE() << "the whole read of " << path << " did not fail";
  return "";
}

/// The read in parts of `path` fails on every rank with the whole read's message, `expected`.
void expect_part_read_fails_as(const std::string& path, const std::string& expected) {
  try {
    read_grain_part(MPI_COMM_WORLD, path, -1, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(ends_with(e.what(), expected)) << e.what() << "\n  expected: " << expected;
  }
}

TEST(GrainPart, HoldsTheHomeGrainsOfTheWholeSpatialOrderAsTheWholeReadGivesThem) {
  const std::string path = testing::scratch_path("grain_part.h5");
  write_granet_hdf5(path, stored_packing());
  const ReadResult whole = read_packing(path);
  std::size_t wrapped = 0;
  const GrainPart part = read_grain_part(MPI_COMM_WORLD, path, -1, {}, &wrapped);
  EXPECT_EQ(wrapped, 2u);
  EXPECT_EQ(part.n_grains, 2400u);
  EXPECT_TRUE(std::is_sorted(part.global.begin(), part.global.end()));
  const std::vector<bool> home = home_grains(spatial_order(whole.packing), world_rank(), world_size());
  std::size_t n_home = 0;
  for (std::size_t k = 0; k < part.n_held(); ++k) {
    const std::size_t g = part.global[k];
    ASSERT_LT(g, whole.packing.n_grains());
    EXPECT_EQ(part.home[k], home[g]) << "grain " << g;
    EXPECT_EQ(part.owner[k] == world_rank(), home[g]);
    n_home += part.home[k] ? 1 : 0;
    EXPECT_EQ(part.packing.id[k], whole.packing.id[g]);
    EXPECT_EQ(part.packing.position[k], whole.packing.position[g]);  // wrapped alike, to the bit
    EXPECT_EQ(part.packing.diameter[k], whole.packing.diameter[g]);
    EXPECT_EQ(part.packing.velocity[k], whole.packing.velocity[g]);
    EXPECT_EQ(part.packing.angular_velocity[k], whole.packing.angular_velocity[g]);
    const Eigen::Vector3i expected_shift = g == 5 ? Eigen::Vector3i(-1, 0, 0) : g == 609 ? Eigen::Vector3i(0, 2, 1)
                                                                                         : Eigen::Vector3i::Zero();
    EXPECT_EQ(part.shift[k], expected_shift) << "grain " << g;
  }
  EXPECT_EQ(n_home, static_cast<std::size_t>(std::count(home.begin(), home.end(), true)));
  EXPECT_EQ(part.packing.material.youngs_modulus, whole.packing.material.youngs_modulus);
  EXPECT_TRUE(part.packing.has_contacts);
  EXPECT_FALSE(part.packing.holds_every_stored_contact());  // none read yet
  if (world_size() == 1) {
    EXPECT_EQ(part.n_held(), 2400u);
    EXPECT_TRUE(part.neighbours.empty());
  } else {
    // A slab and its halo: more than its own grains, far fewer than all of them.
    EXPECT_GT(part.n_held(), n_home);
    EXPECT_LT(part.n_held(), 2400u);
  }
}

TEST(GrainPart, ItsContactsAreTheWholeNetworksContactsOfItsHomeGrains) {
  const std::string path = testing::scratch_path("grain_part_contacts.h5");
  write_granet_hdf5(path, stored_packing());
  const Packing whole = read_packing(path).packing;
  const GrainPart part = read_grain_part(MPI_COMM_WORLD, path, -1, {});
  std::vector<bool> home(whole.n_grains(), false);
  for (std::size_t k = 0; k < part.n_held(); ++k) home[part.global[k]] = part.home[k];
  const std::vector<Contact> expected = find_contacts(whole, &home);
  const std::vector<Contact> found = find_contacts(part.packing, &part.home);
  ASSERT_EQ(found.size(), expected.size());
  ASSERT_GT(found.size(), 0u);
  for (std::size_t c = 0; c < found.size(); ++c) {
    EXPECT_EQ(part.global[found[c].i], expected[c].i);
    EXPECT_EQ(part.global[found[c].j], expected[c].j);
    EXPECT_EQ(found[c].image, expected[c].image);
    EXPECT_EQ(found[c].branch, expected[c].branch);
    EXPECT_EQ(found[c].overlap, expected[c].overlap);
  }
}

TEST(GrainPart, ARandomPolydisperseGasSplitsLikeTheWholeOrder) {
  // Rows given in memory, uneven diameters: bins split between ranks, grains near every face.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing whole;
  whole.cell = Cell::orthogonal(9, 8, 11);
  for (int k = 0; k < 700; ++k)
    whole.add_grain(1000 - k, Eigen::Vector3d(9 * u(rng), 8 * u(rng), 11 * u(rng)), 0.5 + 0.4 * u(rng));
  const std::vector<std::size_t> first = even_blocks(whole.n_grains(), world_size());
  const std::size_t begin = first[static_cast<std::size_t>(world_rank())], end = first[static_cast<std::size_t>(world_rank()) + 1];
  Packing rows = whole;
  rows.id.assign(whole.id.begin() + begin, whole.id.begin() + end);
  rows.position.assign(whole.position.begin() + begin, whole.position.begin() + end);
  rows.diameter.assign(whole.diameter.begin() + begin, whole.diameter.begin() + end);
  rows.velocity.assign(whole.velocity.begin() + begin, whole.velocity.begin() + end);
  rows.angular_velocity.assign(whole.angular_velocity.begin() + begin, whole.angular_velocity.begin() + end);
  const GrainPart part = distribute_grains(MPI_COMM_WORLD, rows, {}, begin, whole.n_grains());
  const std::vector<bool> home = home_grains(spatial_order(whole), world_rank(), world_size());
  std::vector<bool> held(whole.n_grains(), false);
  for (std::size_t k = 0; k < part.n_held(); ++k) {
    held[part.global[k]] = true;
    EXPECT_EQ(part.home[k], home[part.global[k]]);
    EXPECT_EQ(part.packing.position[k], whole.position[part.global[k]]);
  }
  for (std::size_t g = 0; g < home.size(); ++g) {
    if (home[g]) {
      EXPECT_TRUE(held[g]) << "home grain " << g;
    }
  }
  // Every grain within reach of a home grain (the largest diameter) is held.
  for (std::size_t a = 0; a < whole.n_grains(); ++a) {
    if (!home[a]) continue;
    for (std::size_t b = 0; b < whole.n_grains(); ++b) {
      const Eigen::Vector3d r = whole.cell.min_image(whole.position[b] - whole.position[a]);
      if (r.norm() < 0.9) {
        EXPECT_TRUE(held[b]) << "grain " << b << " near home grain " << a;
      }
    }
  }
}

TEST(GrainPart, TheHaloExchangeGivesEachHaloGrainItsOwnersValue) {
  const std::string path = testing::scratch_path("grain_part_halo.h5");
  write_granet_hdf5(path, stored_packing());
  const GrainPart part = read_grain_part(MPI_COMM_WORLD, path, -1, {});
  std::vector<long long> index(part.n_held(), -1);
  std::vector<unsigned char> byte(part.n_held(), 255);
  for (std::size_t k = 0; k < part.n_held(); ++k) {
    if (!part.home[k]) continue;
    index[k] = static_cast<long long>(part.global[k]);
    byte[k] = static_cast<unsigned char>(part.global[k] % 251);
  }
  exchange_halo(MPI_COMM_WORLD, part, index);
  exchange_halo(MPI_COMM_WORLD, part, byte);
  for (std::size_t k = 0; k < part.n_held(); ++k) {
    EXPECT_EQ(index[k], static_cast<long long>(part.global[k]));
    EXPECT_EQ(byte[k], part.global[k] % 251);
  }
  std::size_t received = 0;
  for (const GrainPart::Neighbour& n : part.neighbours) received += n.receive.size();
  EXPECT_EQ(received, static_cast<std::size_t>(std::count(part.home.begin(), part.home.end(), false)));
}

TEST(GrainPart, ADuplicateIdFailsEveryRankAsTheWholeReadWordsIt) {
  // Grains 3 and 1300 are read by different ranks (on two), which alone see nothing wrong; 1200
  // and 1350 by one. The whole read names the first grain whose id an earlier one has: 1300.
  Packing p = stored_packing();
  p.id[1300] = p.id[3];
  p.id[1350] = p.id[1200];
  const std::string path = testing::scratch_path("grain_part_duplicate.h5");
  write_granet_hdf5(path, p);
  const std::string expected = whole_read_error(path);
  ASSERT_NE(expected.find("duplicate id (also grain number 4)"), std::string::npos) << expected;
  expect_part_read_fails_as(path, expected);
}

TEST(GrainPart, ABadRowFailsEveryRankNamingIt) {
  Packing p = stored_packing();
  p.diameter[790] = -1.0;
  const std::string path = testing::scratch_path("grain_part_bad_row.h5");
  write_granet_hdf5(path, p);
  const std::string expected = whole_read_error(path);
  ASSERT_NE(expected.find("entry 790"), std::string::npos) << expected;
  expect_part_read_fails_as(path, expected);
  EXPECT_THROW(read_grain_part(MPI_COMM_WORLD, path + ".missing", -1, {}), InputError);
}

TEST(GrainPart, ItsNetworkIsTheWholeNetworksPartWithItsForcesRattlersAndStaleContacts) {
  Packing p = stored_packing();
  // Two stale stored contacts: grain 10 with the grain farthest from it (beyond any halo), and
  // with its nearest grain it does not touch.
  std::size_t farthest = 0, nearest_apart = 0;
  double far = 0.0, near = 1e300;
  for (std::size_t k = 0; k < p.n_grains(); ++k) {
    if (k == 10) continue;
    const double d = p.cell.min_image(p.position[k] - p.position[10]).norm();
    if (d > far) far = d, farthest = k;
    if (d > 0.5 * (p.diameter[k] + p.diameter[10]) && d < near) near = d, nearest_apart = k;
  }
  for (std::size_t other : {farthest, nearest_apart}) {
    StoredContact stale;
    stale.i = other;  // stored as (j, i) for the one, so that the lower grain is either
    stale.j = 10;
    stale.normal_force = 1.0;
    p.contacts.push_back(stale);
  }
  const std::string path = testing::scratch_path("grain_part_network.h5");
  write_granet_hdf5(path, p);
  const Packing whole = read_packing(path).packing;
  const ContactNetwork expected = build_contact_network(whole);
  EXPECT_EQ(expected.n_stale_stored_contacts, build_contact_network(stored_packing()).n_stale_stored_contacts + 2);
  ASSERT_GT(expected.n_rattlers, 0u);

  GrainPart grains = read_grain_part(MPI_COMM_WORLD, path, -1, {});
  // Its stored contacts must be read before its network is built, on every rank.
  EXPECT_THROW(build_network_part(MPI_COMM_WORLD, grains), InputError);
  read_stored_contacts_of_part(MPI_COMM_WORLD, path, -1, grains);
  if (world_size() > 1) {
    EXPECT_LT(grains.packing.contacts.size(), whole.contacts.size());
  } else {
    EXPECT_EQ(grains.packing.contacts.size(), whole.contacts.size());  // every grain is held
  }
  const ContactNetwork part = build_network_part(MPI_COMM_WORLD, grains);

  std::map<std::pair<std::size_t, std::size_t>, std::size_t> index;
  std::size_t touching_home = 0;
  std::vector<bool> home(whole.n_grains(), false);
  for (std::size_t k = 0; k < grains.n_held(); ++k) home[grains.global[k]] = grains.home[k];
  for (std::size_t c = 0; c < expected.contacts.size(); ++c) {
    index[{expected.contacts[c].i, expected.contacts[c].j}] = c;
    touching_home += home[expected.contacts[c].i] || home[expected.contacts[c].j] ? 1 : 0;
  }
  ASSERT_EQ(part.contacts.size(), touching_home);
  std::size_t with_tangential = 0;
  for (std::size_t c = 0; c < part.contacts.size(); ++c) {
    const auto found = index.find({grains.global[part.contacts[c].i], grains.global[part.contacts[c].j]});
    ASSERT_NE(found, index.end());
    EXPECT_EQ(part.normal_force[c], expected.normal_force[found->second]);
    EXPECT_EQ(part.tangential_force[c], expected.tangential_force[found->second]);
    with_tangential += part.tangential_force[c].norm() > 0.0 ? 1 : 0;
  }
  EXPECT_GT(with_tangential, 0u);
  for (std::size_t k = 0; k < grains.n_held(); ++k)
    EXPECT_EQ(part.is_rattler[k], expected.is_rattler[grains.global[k]]) << "grain " << grains.global[k];
  EXPECT_EQ(part.n_rattlers, expected.n_rattlers);
  EXPECT_EQ(part.n_stale_stored_contacts, expected.n_stale_stored_contacts);
}

TEST(GrainPart, RanksWithoutGrainsJoinEveryCollective) {
  // One grain: on two or three ranks, all but one hold nothing, and must still take part in the
  // network's, the summary's and the checks' sums (or the others would wait for them).
  Packing one;
  one.cell = Cell::orthogonal(5e-3, 5e-3, 5e-3);
  one.add_grain(7, Eigen::Vector3d(1e-3, 2e-3, 3e-3), 1e-3);
  const std::string path = testing::scratch_path("grain_part_one.h5");
  write_granet_hdf5(path, one);
  const GrainPart grains = read_grain_part(MPI_COMM_WORLD, path, -1, {});
  EXPECT_EQ(grains.n_held(), world_rank() == 0 ? 1u : 0u);
  const ContactNetwork part = build_network_part(MPI_COMM_WORLD, grains);
  EXPECT_TRUE(part.is_part());
  EXPECT_EQ(part.n_rattlers, 1u);
  const StateSummary s = summarize(grains.packing, part);
  EXPECT_EQ(s.n_grains, 1u);
  EXPECT_EQ(s.n_backbone_contacts, 0u);
  EXPECT_NEAR(s.solid_fraction, grain_volume(1e-3) / 1.25e-7, 1e-15);
  const ElasticDofs dofs = number_elastic_dofs(grains.packing, part);
  EXPECT_EQ(dofs.n_nodes(), 0u);
  EXPECT_FALSE(check_physics(grains.packing, part, s, {}).empty());
}

}  // namespace
}  // namespace granet::network
