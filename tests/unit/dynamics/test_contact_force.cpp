// The engine's contact force on one pair: the frictionless and undamped cases the force loop
// short-cuts (contact_force.hpp), against the law and the tangential spring they stand for.
#include <gtest/gtest.h>

#include <cmath>

#include "granet/core/hertz_mindlin.hpp"
#include "granet/dynamics/contact_force.hpp"

namespace granet::dynamics {
namespace {

constexpr double kDiameter = 1e-3, kOverlap = 1e-6, kReducedMass = 1e-6, kDt = 1e-7;

/// A contact along z that opens at 1e-3 m/s while sliding along x at 0.05 m/s.
ContactKinematics sliding_contact() {
  ContactKinematics motion;
  motion.normal = Eigen::Vector3d(0.0, 0.0, 1.0);
  motion.overlap = kOverlap;
  motion.relative_velocity = Eigen::Vector3d(0.05, 0.0, 1e-3);
  motion.twist_angle = 1e-4;
  motion.dt = kDt;
  return motion;
}

/// The pair's constants, undamped.
ContactConstants undamped() {
  ContactConstants constants;
  constants.contact_diameter = kDiameter;
  constants.reduced_mass = kReducedMass;
  return constants;
}

HertzMindlinLaw law_with(double friction) {
  Material material;
  material.friction = friction;
  return HertzMindlinLaw(material);
}

TEST(ContactForce, AFrictionlessContactCarriesItsNormalForceAlongTheNormalOnly) {
  const HertzMindlinLaw law = law_with(0.0);
  ContactConstants constants = undamped();
  constants.normal_damping = 0.5;
  Eigen::Vector3d spring(3.0, -1.0, 0.0);  // whatever a frictional past left: mu = 0 caps it to zero
  double spring_stiffness = 1.0;
  const ContactForce c = contact_force(law, constants, sliding_contact(), spring, spring_stiffness);
  const ContactResponse elastic = law.respond(kDiameter, kOverlap);
  // F_N minus the normal damping 2 zeta sqrt(m* K_N) v_n (v_n = 1e-3 m/s, opening).
  const double expected = elastic.normal_force - 2.0 * 0.5 * std::sqrt(kReducedMass * elastic.normal_stiffness) * 1e-3;
  ASSERT_GT(expected, 0.0);
  EXPECT_DOUBLE_EQ(c.force.z(), expected);
  EXPECT_EQ(c.force.x(), 0.0);
  EXPECT_EQ(c.force.y(), 0.0);
  EXPECT_FALSE(c.sliding);
  EXPECT_EQ(spring, Eigen::Vector3d::Zero());
  // Still marked as touching, with this step's K_T, as the capped spring would be.
  EXPECT_EQ(spring_stiffness, elastic.tangential_stiffness);
}

TEST(ContactForce, FrictionSwitchedOnStartsTheSpringFromZero) {
  // A contact that carried a spring, then a frictionless step, then a frictional one: the
  // frictionless step forgets the spring, so the frictional step gives -K_T times its own
  // tangential displacement alone.
  const ContactConstants constants = undamped();
  Eigen::Vector3d spring(0.1, 0.05, 0.0);
  double spring_stiffness = 2e6;
  ContactKinematics motion = sliding_contact();
  motion.relative_velocity = Eigen::Vector3d(1e-4, 0.0, 0.0);  // stuck at mu = 0.3
  contact_force(law_with(0.0), constants, motion, spring, spring_stiffness);
  const ContactForce c = contact_force(law_with(0.3), constants, motion, spring, spring_stiffness);
  const ContactResponse elastic = law_with(0.3).respond(kDiameter, kOverlap);
  EXPECT_FALSE(c.sliding);
  EXPECT_DOUBLE_EQ(c.force.x(), -elastic.tangential_stiffness * 1e-4 * kDt);
  EXPECT_DOUBLE_EQ(c.force.z(), elastic.normal_force);
}

TEST(ContactForce, AFrictionlessContactKeepsItsTangentialDamping) {
  // mu = 0 skips the spring, not the viscous tangential force: -2 zeta sqrt(m* K_T) v_t.
  const HertzMindlinLaw law = law_with(0.0);
  ContactConstants constants = undamped();
  constants.tangential_damping = 0.2;
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
  double spring_stiffness = 0.0;
  const ContactForce c = contact_force(law, constants, sliding_contact(), spring, spring_stiffness);
  const ContactResponse elastic = law.respond(kDiameter, kOverlap);
  const double expected = -2.0 * 0.2 * std::sqrt(kReducedMass * elastic.tangential_stiffness) * 0.05;
  ASSERT_LT(expected, 0.0);
  EXPECT_DOUBLE_EQ(c.force.x(), expected);
  EXPECT_EQ(c.force.y(), 0.0);
  EXPECT_DOUBLE_EQ(c.force.z(), elastic.normal_force);  // no normal damping asked
  EXPECT_EQ(spring, Eigen::Vector3d::Zero());
}

TEST(ContactForce, OnlyFrictionOrADampingReadsTheRelativeMotion) {
  // The force loop skips the relative velocity and twist where needs_relative_motion says so:
  // the force must then not depend on them.
  ContactConstants damped = undamped();
  damped.normal_damping = 0.1;
  EXPECT_TRUE(needs_relative_motion(law_with(0.3), undamped()));
  EXPECT_TRUE(needs_relative_motion(law_with(0.0), damped));
  ASSERT_FALSE(needs_relative_motion(law_with(0.0), undamped()));
  ContactKinematics still = sliding_contact();
  still.relative_velocity.setZero();
  still.twist_angle = 0.0;
  Eigen::Vector3d spring_a = Eigen::Vector3d::Zero(), spring_b = spring_a;
  double stiffness_a = 0.0, stiffness_b = 0.0;
  const ContactForce moving = contact_force(law_with(0.0), undamped(), sliding_contact(), spring_a, stiffness_a);
  const ContactForce at_rest = contact_force(law_with(0.0), undamped(), still, spring_b, stiffness_b);
  EXPECT_EQ(moving.force, at_rest.force);
  EXPECT_EQ(spring_a, spring_b);
  EXPECT_EQ(stiffness_a, stiffness_b);
}

TEST(ContactForce, AnUndampedFrictionalContactIsTheLawAndTheSpring) {
  // No damping: the normal force is F_N itself; friction 0.3 caps the spring at 0.3 F_N.
  const HertzMindlinLaw law = law_with(0.3);
  const ContactConstants constants = undamped();
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
  double spring_stiffness = 0.0;
  ContactKinematics motion = sliding_contact();
  motion.relative_velocity = Eigen::Vector3d(5.0, 0.0, 0.0);
  const ContactForce c = contact_force(law, constants, motion, spring, spring_stiffness);
  const ContactResponse elastic = law.respond(kDiameter, kOverlap);
  EXPECT_TRUE(c.sliding);  // K_T (5 m/s) dt, 0.5 N, is beyond 0.3 F_N, 0.24 N
  EXPECT_DOUBLE_EQ(c.force.z(), elastic.normal_force);
  EXPECT_DOUBLE_EQ(c.force.x(), -0.3 * elastic.normal_force);
}

}  // namespace
}  // namespace granet::dynamics
