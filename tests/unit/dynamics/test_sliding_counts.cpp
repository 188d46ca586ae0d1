// What the engine reports of its contacts' friction: the sliding count and the fraction at the
// Coulomb limit (compress's near_coulomb_fraction), with friction and without.
#include <gtest/gtest.h>

#include "granet/dynamics/engine.hpp"
#include "lattice_factory.hpp"

namespace granet::dynamics {
namespace {

/// 108 overlapping grains after a shear of 1e-5, which loads every contact's tangential spring
/// that has a tangential relative displacement, then one step.
Engine sheared(double friction) {
  Engine engine(testing::perturbed_fcc(3, 1e-3, 1.5e-4, 0.001, 5e-5, 3), EngineParameters{}, CellControl::fixed());
  engine.set_friction(friction);
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(0, 1) = shear(1, 0) = 0.5e-5;
  engine.apply_strain(shear);
  engine.step();
  return engine;
}

TEST(SlidingCounts, AtATinyFrictionTheShearedContactsAreAtTheCoulombLimit) {
  const Engine engine = sheared(1e-9);
  ASSERT_GT(engine.n_contacts(), 0u);
  // Every contact of the fcc's twelve directions but those along (1, +-1, 0), which the shear
  // only stretches, slides: 8 of 12 at least.
  EXPECT_GE(engine.fraction_near_coulomb(), 8.0 / 12.0);
  EXPECT_GE(static_cast<double>(engine.n_sliding()), 8.0 / 12.0 * static_cast<double>(engine.n_contacts()));
}

TEST(SlidingCounts, WithoutFrictionNoContactIsSlidingNorAtTheLimit) {
  const Engine engine = sheared(0.0);
  ASSERT_GT(engine.n_contacts(), 0u);
  EXPECT_EQ(engine.n_sliding(), 0u);
  EXPECT_EQ(engine.fraction_near_coulomb(), 0.0);  // |F_T| = 0 = mu F_N: not at a limit
}

TEST(SlidingCounts, AtAHighFrictionNoContactSlides) {
  const Engine engine = sheared(10.0);
  ASSERT_GT(engine.n_contacts(), 0u);
  EXPECT_EQ(engine.n_sliding(), 0u);
  EXPECT_EQ(engine.fraction_near_coulomb(), 0.0);
}

}  // namespace
}  // namespace granet::dynamics
