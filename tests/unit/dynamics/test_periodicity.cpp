// Periodic boundaries: a colliding pair that crosses every face and corner of a small cell
// feels exactly the forces of the same pair at rest in the middle of it.
#include <gtest/gtest.h>

#include <cmath>

#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {
namespace {

constexpr double kD = 1e-3;

/// A pair about to collide obliquely (normal and tangential relative velocity, spins), moving
/// as a whole with `drift`.
Packing pair(const Eigen::Vector3d& drift, const Eigen::Vector3d& shift) {
  Packing p;
  const double l = 2.5 * kD;
  p.cell = Cell::orthogonal(l, l, l);
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 0.4, -0.3).normalized();
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.5 * l) + shift;
  const double distance = 0.95 * kD * (1.0 - 1e-5);  // just touching, and approaching
  p.add_grain(1, centre - 0.5 * distance * n, kD);
  p.add_grain(2, centre + 0.5 * distance * n, 0.9 * kD);
  p.velocity[0] = drift + 0.02 * n + Eigen::Vector3d(0.0, 0.01, 0.0);
  p.velocity[1] = drift - 0.02 * n;
  p.angular_velocity[0] = Eigen::Vector3d(3.0, 0.0, 1.0);
  p.material.friction = 0.5;
  p.wrap_into_cell();
  return p;
}

TEST(Periodicity, PairCrossingEveryFaceFeelsTheForcesOfThePairAtRest) {
  EngineParameters parameters;
  parameters.normal_damping = 0.3;
  parameters.reference_stress = 1e7;
  const Eigen::Vector3d drift(21.0, 15.0, -18.0);  // m/s: several cell widths during the run
  Engine moving(pair(drift, Eigen::Vector3d::Zero()), parameters, CellControl::fixed());
  Engine resting(pair(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.3, -0.2, 0.1) * kD), parameters, CellControl::fixed());
  ASSERT_EQ(moving.time_step(), resting.time_step());
  const Cell cell = pair(drift, Eigen::Vector3d::Zero()).cell;
  double largest_force = 0.0, largest_difference = 0.0, travelled = 0.0;
  int steps_in_contact = 0;
  for (int k = 0; k < 8000; ++k) {
    moving.step();
    resting.step();
    const Packing a = moving.packing(), b = resting.packing();
    const Eigen::Vector3d ra = cell.min_image(a.position[1] - a.position[0]);
    const Eigen::Vector3d rb = cell.min_image(b.position[1] - b.position[0]);
    ASSERT_LT((ra - rb).norm(), 1e-10 * kD) << "step " << k;
    largest_force = std::max(largest_force, a.reported_force[1].norm());
    largest_difference = std::max(largest_difference, (a.reported_force[1] - b.reported_force[1]).norm());
    if (moving.n_contacts() > 0) ++steps_in_contact;
    travelled = drift.norm() * moving.time();
  }
  EXPECT_GT(steps_in_contact, 50);
  EXPECT_GT(travelled, 3 * 2.5 * kD) << "the pair must cross faces several times";
  EXPECT_GT(largest_force, 0.0);
  EXPECT_LT(largest_difference, 1e-9 * largest_force);
  EXPECT_EQ(moving.n_contacts(), resting.n_contacts());
}

}  // namespace
}  // namespace granet::dynamics
