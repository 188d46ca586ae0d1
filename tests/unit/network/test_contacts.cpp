#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "granet/core/error.hpp"
#include "granet/network/contact_network.hpp"
#include "lattice_factory.hpp"

namespace granet::network {
namespace {

/// O(N^2) reference for the linked-cell search.
std::size_t brute_force_count(const Packing& p) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.n_grains(); ++i)
    for (std::size_t j = i + 1; j < p.n_grains(); ++j) {
      const double distance = p.cell.min_image(p.position[j] - p.position[i]).norm();
      if (distance < 0.5 * (p.diameter[i] + p.diameter[j])) ++count;
    }
  return count;
}

TEST(Contacts, SimpleCubicHasSixPerGrainAcrossFaces) {
  const Packing p = testing::simple_cubic(3, 1.0, 0.01);
  const auto contacts = find_contacts(p);
  EXPECT_EQ(contacts.size(), 3u * 27u);
  for (const Contact& c : contacts) {
    EXPECT_NEAR(c.overlap, 0.01, 1e-14);
    EXPECT_NEAR(c.branch.norm(), 0.99, 1e-14);
    EXPECT_NEAR(c.normal.cwiseAbs().maxCoeff(), 1.0, 1e-15);
    // Branch vector from the stored image shift, exactly as the matrices will use it.
    const Eigen::Vector3d branch = p.position[c.j] + p.cell.h() * c.image.cast<double>() - p.position[c.i];
    EXPECT_TRUE(branch.isApprox(c.branch, 1e-14));
  }
}

TEST(Contacts, CrossingEveryFaceAndCornerMatchesUnwrappedImages) {
  // Grain 1 near the cell's corner, its neighbours across each face, edge and the corner.
  Packing p;
  p.cell = Cell::orthogonal(10, 10, 10);
  p.add_grain(1, Eigen::Vector3d(0.1, 0.1, 0.1), 1.0);
  p.add_grain(2, Eigen::Vector3d(9.6, 9.6, 9.6), 1.0);  // across the corner: |r| = sqrt(3)*0.5
  p.add_grain(3, Eigen::Vector3d(9.3, 0.1, 0.1), 1.0);  // across face x: |r| = 0.8
  p.add_grain(4, Eigen::Vector3d(5, 5, 5), 1.0);        // far from all
  const auto contacts = find_contacts(p);
  ASSERT_EQ(contacts.size(), 3u);  // 1-2, 1-3, and 2-3 across faces y and z
  EXPECT_EQ(contacts[0].i, 0u);
  EXPECT_EQ(contacts[0].j, 1u);
  EXPECT_EQ(contacts[0].image, Eigen::Vector3i(-1, -1, -1));
  EXPECT_TRUE(contacts[0].branch.isApprox(Eigen::Vector3d(-0.5, -0.5, -0.5)));
  EXPECT_EQ(contacts[1].image, Eigen::Vector3i(-1, 0, 0));
  EXPECT_NEAR(contacts[1].overlap, 0.2, 1e-12);
  EXPECT_EQ(contacts[2].i, 1u);
  EXPECT_EQ(contacts[2].j, 2u);
  EXPECT_EQ(contacts[2].image, Eigen::Vector3i(0, 1, 1));
}

TEST(Contacts, LinkedCellsAgreeWithAllPairsOnRandomGas) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing p;
  p.cell = Cell::orthogonal(8, 9, 10);
  for (int k = 0; k < 600; ++k) p.add_grain(k, Eigen::Vector3d(8 * u(rng), 9 * u(rng), 10 * u(rng)), 1.0 + 0.2 * u(rng));
  const auto contacts = find_contacts(p);
  EXPECT_GT(contacts.size(), 100u);
  EXPECT_EQ(contacts.size(), brute_force_count(p));
}

TEST(Contacts, RefusesCellsTooSmallForUniqueImages) {
  const Packing p = testing::simple_cubic(2, 1.0, 0.01);
  EXPECT_THROW(find_contacts(p), InputError);
}

TEST(Rattlers, ChainsAndDanglingEndsArePruned) {
  // Triangle 0-1-2 (backbone), a dangling path 2-3-4, and an isolated grain 5.
  std::vector<Contact> contacts;
  auto add = [&](std::size_t i, std::size_t j) {
    Contact c;
    c.i = i;
    c.j = j;
    contacts.push_back(c);
  };
  add(0, 1);
  add(1, 2);
  add(0, 2);
  add(2, 3);
  add(3, 4);
  const auto rattler = find_rattlers(6, contacts);
  EXPECT_EQ(rattler, (std::vector<bool>{false, false, false, true, true, true}));
}

TEST(ContactNetwork, StoredTangentialForcesAreMatchedInEitherOrientation) {
  Packing p = testing::pair(1.0, 0.01, Eigen::Vector3d::UnitX());
  p.has_contacts = true;
  StoredContact stored;
  stored.i = 1;  // stored as (j, i): force and image flip
  stored.j = 0;
  stored.tangential_force = Eigen::Vector3d(0, 2, 0);
  p.contacts.push_back(stored);
  StoredContact stale;
  stale.i = 0;
  stale.j = 1;
  stale.image = Eigen::Vector3i(1, 0, 0);  // a far image: no longer touching
  p.contacts.push_back(stale);
  const ContactNetwork network = build_contact_network(p);
  ASSERT_EQ(network.contacts.size(), 1u);
  EXPECT_TRUE(network.tangential_force[0].isApprox(Eigen::Vector3d(0, -2, 0)));
  EXPECT_EQ(network.n_stale_stored_contacts, 1u);
}

}  // namespace
}  // namespace granet::network
