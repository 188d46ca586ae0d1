// The cell under imposed stress: isotropic pressure and the oedometric state.
#include <gtest/gtest.h>

#include <cmath>

#include "granet/dynamics/relaxation.hpp"
#include "lattice_factory.hpp"

namespace granet::dynamics {
namespace {

constexpr double kD = 1e-3;

Packing small_packing() {
  // 108 grains, diameters +-0.3 %, overlaps near those of a 1 MPa state.
  return testing::perturbed_fcc(3, kD, 6e-4, 0.003, 2e-4, 7);
}

/// Contact part of eq. (5) from the stored contacts, independently of the engine's sum.
Eigen::Matrix3d contact_stress(const Packing& p) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (const StoredContact& c : p.contacts) {
    const Eigen::Vector3d r = p.position[c.j] + p.cell.h() * c.image.cast<double>() - p.position[c.i];
    s += (c.normal_force * r.normalized() + c.tangential_force) * r.transpose();
  }
  return s / p.cell.volume();
}

RelaxationOptions options() {
  RelaxationOptions o;
  o.max_steps = 400000;
  return o;
}

TEST(CellControl, ReachesAnImposedIsotropicPressureInEquilibrium) {
  const double pressure = 1e6;
  EngineParameters parameters;
  Engine engine(small_packing(), parameters, CellControl::isotropic(pressure));
  const RelaxationResult result = relax(engine, options());
  ASSERT_TRUE(result.converged) << "force " << result.report.force_imbalance << " torque "
                                << result.report.torque_imbalance << " stress " << result.report.stress_error
                                << " kinetic " << result.report.kinetic_ratio << " after " << result.steps;
  const Packing p = engine.packing();
  const Eigen::Matrix3d sigma = contact_stress(p);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(sigma(a, a) / pressure, 1.0, 1e-4) << a;
  EXPECT_LT((sigma - engine.stress()).norm(), 1e-6 * pressure) << "kinetic part must be negligible";
  EXPECT_LT(result.report.force_imbalance, 1e-4);
  EXPECT_GT(result.report.contacts, 300u);
}

TEST(CellControl, OedometricStateKeepsLateralStrainsExactlyZero) {
  const double sigma1 = 1e6;
  const Packing start = small_packing();
  Engine engine(start, EngineParameters{}, CellControl::oedometric(sigma1));
  const RelaxationResult result = relax(engine, options());
  ASSERT_TRUE(result.converged) << "stress " << result.report.stress_error << " after " << result.steps;
  EXPECT_EQ(engine.strain()(1, 1), 0.0);
  EXPECT_EQ(engine.strain()(2, 2), 0.0);
  EXPECT_EQ(engine.cell_matrix()(1, 1), start.cell.h()(1, 1));
  EXPECT_EQ(engine.cell_matrix()(2, 2), start.cell.h()(2, 2));
  EXPECT_NE(engine.strain()(0, 0), 0.0);
  const Eigen::Matrix3d sigma = contact_stress(engine.packing());
  EXPECT_NEAR(sigma(0, 0) / sigma1, 1.0, 1e-4);
}

}  // namespace
}  // namespace granet::dynamics
