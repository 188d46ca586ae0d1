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
  // The shear stresses are imposed too (zero): the cell tilts to relax the perturbed crystal's
  // small shear stresses, which changes h_22 and h_33 at second order in the tilt only.
  const Eigen::Matrix3d& h = engine.cell_matrix();
  const Eigen::Matrix3d off_diagonal = h - Eigen::Matrix3d(h.diagonal().asDiagonal());
  const double tilt = off_diagonal.cwiseAbs().maxCoeff() / h(0, 0);
  EXPECT_LE(std::abs(h(1, 1) / start.cell.h()(1, 1) - 1.0), 2.0 * tilt * tilt);
  EXPECT_LE(std::abs(h(2, 2) / start.cell.h()(2, 2) - 1.0), 2.0 * tilt * tilt);
  EXPECT_NE(engine.strain()(0, 0), 0.0);
  const Eigen::Matrix3d sigma = contact_stress(engine.packing());
  EXPECT_NEAR(sigma(0, 0) / sigma1, 1.0, 1e-4);
}

TEST(CellControl, ReachesImposedShearStressesByTiltingTheCell) {
  const double pressure = 1e6;
  Eigen::Matrix<double, 6, 1> target;
  target << pressure, pressure, pressure, -0.03 * pressure, 0.0, 0.05 * pressure;  // 11 22 33 23 31 12
  Engine engine(small_packing(), EngineParameters{}, CellControl::stress_tensor(target));
  const RelaxationResult result = relax(engine, options());
  ASSERT_TRUE(result.converged) << "stress " << result.report.stress_error << " after " << result.steps;
  const Eigen::Matrix3d sigma = contact_stress(engine.packing());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(sigma(a, a) / pressure, 1.0, 1e-4) << a;
  EXPECT_NEAR(sigma(1, 2) / pressure, -0.03, 1e-4);
  EXPECT_NEAR(sigma(2, 0) / pressure, 0.0, 1e-4);
  EXPECT_NEAR(sigma(0, 1) / pressure, 0.05, 1e-4);
  // Compression positive: a positive sigma_12 is reached by a positive shear strain eps_12, a
  // negative sigma_23 by a negative eps_23; the velocity gradient stayed symmetric (no spin).
  EXPECT_GT(engine.strain()(0, 1), 1e-5);
  EXPECT_LT(engine.strain()(1, 2), -1e-6);
  EXPECT_EQ(engine.strain()(0, 1), engine.strain()(1, 0));
  EXPECT_GT(std::abs(engine.cell_matrix()(0, 1)), 1e-5 * engine.cell_matrix()(0, 0));
}

TEST(CellControl, RelaxesTheShearStressOfAShearedCellToZero) {
  const double pressure = 1e6;
  // A shear strain of 1e-4 gives sigma_12 of a few percent of the pressure.
  Engine sheared(small_packing(), EngineParameters{}, CellControl::fixed());
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(0, 1) = shear(1, 0) = 1e-4;
  sheared.apply_strain(shear);
  ASSERT_GT(std::abs(sheared.stress()(0, 1)), 1e-2 * pressure);
  const Packing start = sheared.packing();

  Engine free(start, EngineParameters{}, CellControl::isotropic(pressure));
  RelaxationResult result = relax(free, options());
  ASSERT_TRUE(result.converged) << "stress " << result.report.stress_error << " after " << result.steps;
  const Eigen::Matrix3d sigma = contact_stress(free.packing());
  EXPECT_LT(std::abs(sigma(0, 1)), 1e-4 * pressure);
  EXPECT_LT(std::abs(sigma(1, 2)) + std::abs(sigma(2, 0)), 2e-4 * pressure);

  // --fixed-shear: the shear strain stays where the start left it, and so does sigma_12.
  Engine held(start, EngineParameters{}, CellControl::isotropic(pressure).with_fixed_shear());
  result = relax(held, options());
  ASSERT_TRUE(result.converged) << "stress " << result.report.stress_error << " after " << result.steps;
  EXPECT_EQ(held.strain()(0, 1), 0.0);
  EXPECT_GT(std::abs(contact_stress(held.packing())(0, 1)), 1e-2 * pressure);
}

}  // namespace
}  // namespace granet::dynamics
