// core/replicate: a cell repeated n1 x n2 x n3 times keeps every grain and every contact, with
// the same branch vectors and forces, across the big cell's boundary too.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <set>
#include <tuple>

#include "granet/core/error.hpp"
#include "granet/core/replicate.hpp"

namespace granet {
namespace {

/// Three grains in a sheared cell, with contacts inside the cell and across each face.
Packing small_cell() {
  Eigen::Matrix3d h;
  h << 4.0, 0.4, 0.0, 0.0, 3.0, 0.3, 0.0, 0.0, 5.0;
  Packing p;
  p.cell = Cell(h, Eigen::Vector3d(0.5, -1.0, 2.0));
  p.add_grain(7, p.cell.to_cartesian(Eigen::Vector3d(0.1, 0.2, 0.9)), 1.0);
  p.add_grain(3, p.cell.to_cartesian(Eigen::Vector3d(0.6, 0.95, 0.1)), 1.2);
  p.add_grain(11, p.cell.to_cartesian(Eigen::Vector3d(0.9, 0.5, 0.5)), 0.8);
  p.angular_velocity[1] = Eigen::Vector3d(1.0, 2.0, 3.0);
  p.has_contacts = true;
  auto contact = [&](std::size_t i, std::size_t j, Eigen::Vector3i image, double fn) {
    StoredContact c;
    c.i = i;
    c.j = j;
    c.image = image;
    c.normal_force = fn;
    c.tangential_force = Eigen::Vector3d(fn, -fn, 0.5 * fn);
    c.tangential_displacement = Eigen::Vector3d(1e-6 * fn, 0, 0);
    p.contacts.push_back(c);
  };
  contact(0, 1, {0, -1, 1}, 1.0);
  contact(0, 2, {-1, 0, 1}, 2.0);
  contact(1, 2, {0, 0, 0}, 3.0);
  contact(2, 1, {1, -1, 0}, 4.0);
  return p;
}

Eigen::Vector3d branch(const Packing& p, const StoredContact& c) {
  return p.position[c.j] + p.cell.h() * c.image.cast<double>() - p.position[c.i];
}

TEST(Replicate, CopiesGrainsAndContactsWithTheirBranchVectors) {
  const Packing cell = small_cell();
  const std::array<int, 3> times{2, 3, 1};
  const Packing big = replicate(cell, times);
  const std::size_t copies = 6, n = cell.n_grains();
  ASSERT_EQ(big.n_grains(), copies * n);
  ASSERT_EQ(big.contacts.size(), copies * cell.contacts.size());
  EXPECT_NEAR(big.cell.volume(), copies * cell.cell.volume(), 1e-12);
  EXPECT_TRUE(big.cell.origin().isApprox(cell.cell.origin()));
  EXPECT_NO_THROW(big.validate("replica"));  // ids unique, contacts in range
  for (std::size_t k = 0; k < big.n_grains(); ++k) {
    EXPECT_TRUE(big.cell.contains(big.position[k])) << k;
    EXPECT_EQ(big.diameter[k], cell.diameter[k % n]);
    EXPECT_EQ(big.angular_velocity[k], cell.angular_velocity[k % n]);
    // A copy sits at a whole number of cell vectors from its original.
    const Eigen::Vector3d shift = cell.cell.h().inverse() * (big.position[k] - cell.position[k % n]);
    EXPECT_TRUE(shift.isApprox(shift.array().round().matrix(), 1e-12)) << shift.transpose();
  }
  std::set<std::tuple<std::size_t, std::size_t, int, int, int>> seen;
  for (std::size_t c = 0; c < big.contacts.size(); ++c) {
    const StoredContact& r = big.contacts[c];
    const StoredContact& original = cell.contacts[c % cell.contacts.size()];
    EXPECT_EQ(r.i % n, original.i);
    EXPECT_EQ(r.j % n, original.j);
    EXPECT_TRUE(branch(big, r).isApprox(branch(cell, original), 1e-12)) << c;
    EXPECT_EQ(r.normal_force, original.normal_force);
    EXPECT_EQ(r.tangential_force, original.tangential_force);
    EXPECT_EQ(r.tangential_displacement, original.tangential_displacement);
    seen.insert({r.i, r.j, r.image[0], r.image[1], r.image[2]});
  }
  EXPECT_EQ(seen.size(), big.contacts.size()) << "every replicated contact is distinct";
  // Along the axis replicated once the images are unchanged; along axis 1, replicated twice, a
  // contact crossing the cell's face (image -1) crosses the big cell's from copy 0 only and
  // stays inside it from copy 1.
  std::size_t crossing = 0, inside = 0;
  for (std::size_t c = 0; c < big.contacts.size(); ++c) {
    const StoredContact& original = cell.contacts[c % cell.contacts.size()];
    EXPECT_EQ(big.contacts[c].image[2], original.image[2]);
    if (original.image[0] == -1) (big.contacts[c].image[0] == -1 ? crossing : inside) += 1;
  }
  EXPECT_EQ(crossing, 3u);  // 1 contact x 3 copies along axis 2, at copy 0 of axis 1
  EXPECT_EQ(inside, 3u);
}

TEST(Replicate, OnceIsTheIdentityAndBadCountsAreErrors) {
  const Packing cell = small_cell();
  const Packing same = replicate(cell, {1, 1, 1});
  EXPECT_EQ(same.position, cell.position);
  EXPECT_EQ(same.id, cell.id);
  ASSERT_EQ(same.contacts.size(), cell.contacts.size());
  for (std::size_t c = 0; c < cell.contacts.size(); ++c) EXPECT_EQ(same.contacts[c].image, cell.contacts[c].image);
  EXPECT_THROW(replicate(cell, {0, 1, 1}), InputError);
  EXPECT_THROW(replicate(cell, {1, -2, 1}), InputError);
}

}  // namespace
}  // namespace granet
