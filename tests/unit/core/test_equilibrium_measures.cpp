#include <gtest/gtest.h>

#include <cmath>

#include "granet/core/equilibrium_measures.hpp"

namespace granet {
namespace {

// Three grains in a row, 0 - 1 - 2, and a fourth touching only grain 2 (a rattler by the
// rule, whose contact still loads grain 2). Forces chosen by hand.
struct Chain {
  std::vector<double> radius{1.0, 1.0, 2.0, 0.5};
  std::vector<double> mass{1.0, 2.0, 8.0, 0.125};
  std::vector<double> inertia{0.4, 0.8, 12.8, 0.0125};
  std::vector<Eigen::Vector3d> velocity{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0.1, 0), Eigen::Vector3d(0, 0, 0),
                                        Eigen::Vector3d(5, 0, 0)};
  // Grain 1 spins about the chain's axis (unresisted: not counted) and about z (counted).
  std::vector<Eigen::Vector3d> spin{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3.0, 0, 0.5), Eigen::Vector3d(0, 0, 0),
                                    Eigen::Vector3d(0, 0, 0)};
  std::vector<ContactLoad> contacts{
      {0, 1, Eigen::Vector3d::UnitX(), 10.0, Eigen::Vector3d(0, 1.0, 0), 2.0},
      {1, 2, Eigen::Vector3d::UnitX(), 12.0, Eigen::Vector3d::Zero(), 3.0},
      {2, 3, Eigen::Vector3d::UnitY(), 2.0, Eigen::Vector3d::Zero(), 1.0},
  };
};

TEST(EquilibriumMeasures, HandBuiltChain) {
  Chain c;
  const EquilibriumMeasures m = measure_equilibrium(c.contacts, {c.radius, c.mass, c.inertia, c.velocity, c.spin});
  // Rattlers: grain 3 (one contact), then 0 (one contact), then 1 and 2 (one each left): all.
  // A straight chain carries no force by the rattler rule.
  EXPECT_EQ(m.force_carrying_grains, 0u);
  EXPECT_TRUE(std::isinf(m.force_imbalance));
}

TEST(EquilibriumMeasures, TriangleWithAPendant) {
  Chain c;
  // Close the chain into a triangle 0-1-2 (contact 0-2 along a second direction).
  c.contacts.push_back({0, 2, Eigen::Vector3d(1, 1, 0).normalized(), 4.0, Eigen::Vector3d::Zero(), 0.5});
  const EquilibriumMeasures m = measure_equilibrium(c.contacts, {c.radius, c.mass, c.inertia, c.velocity, c.spin});
  EXPECT_EQ(m.contacts, 4u);
  EXPECT_EQ(m.force_carrying_grains, 3u);  // 0, 1, 2; grain 3 is a rattler
  const double mean_fn = (10.0 + 12.0 + 2.0 + 4.0) / 4.0;
  EXPECT_DOUBLE_EQ(m.mean_normal_force, mean_fn);
  // Net forces: on 0: -(10 x + 1 y) - 4 n02; on 1: (10 x + 1 y) - 12 x; on 2: 12 x + 4 n02 - 2 y.
  const Eigen::Vector3d n02 = Eigen::Vector3d(1, 1, 0).normalized();
  const double f0 = (-Eigen::Vector3d(10, 1, 0) - 4.0 * n02).norm();
  const double f1 = (Eigen::Vector3d(10, 1, 0) - Eigen::Vector3d(12, 0, 0)).norm();
  const double f2 = (Eigen::Vector3d(12, 0, 0) + 4.0 * n02 - Eigen::Vector3d(0, 2, 0)).norm();
  EXPECT_NEAR(m.force_imbalance, std::max({f0, f1, f2}) / mean_fn, 1e-14);
  // Torques: only the tangential force of contact 0-1 has a moment: n x F = x x y = z, 1 N.
  // On 0: -R_0 (0, 0, 1); on 1: -R_1 (0, 0, 1). <D> over 0, 1, 2 = (2 + 2 + 4) / 3.
  EXPECT_NEAR(m.torque_imbalance, 1.0 / (mean_fn * 8.0 / 3.0), 1e-14);
  // Kinetic: grain 1's motion relative to the mean velocity of the force-carrying grains 0, 1,
  // 2 (masses 1, 2, 8: drift u = 2 0.1 / 11 along y), i.e. 1/2 (2 0.1^2 - 11 u^2), plus its
  // spin 1/2 0.8 0.5^2 (its spin about x is left out: grain 1's normals are x and x, collinear).
  const double drift = 2.0 * 0.1 / 11.0;
  const double kinetic = 0.5 * (2.0 * 0.01 - 11.0 * drift * drift) + 0.5 * 0.8 * 0.25;
  EXPECT_NEAR(m.kinetic_ratio, kinetic / 3.0 / ((2.0 + 3.0 + 1.0 + 0.5) / 4.0), 1e-14);
}

}  // namespace
}  // namespace granet
