// One contact kernel for the DEM and the network: the engine's per-pair force
// (dynamics::contact_force), differentiated numerically with respect to the displacements and
// rotations of both grains, equals the stiffness G^T diag(K_N, K_T, K_T) G that network/
// assembles for the same pair.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "granet/core/hertz_mindlin.hpp"
#include "granet/dynamics/contact_force.hpp"
#include "granet/network/contact_stiffness.hpp"
#include "granet/network/rigidity_block.hpp"

namespace granet {
namespace {

using Vector12 = Eigen::Matrix<double, 12, 1>;
using Matrix12 = Eigen::Matrix<double, 12, 12>;

struct Pair {
  Eigen::Vector3d xi, xj;
  double di, dj;
};

/// Generalized force (F_i, T_i, F_j, T_j) on the two grains after one engine step that moves
/// them by q = (u_i, theta_i, u_j, theta_j), from a fresh contact (no tangential history).
Vector12 generalized_force(const HertzMindlinLaw& law, const Pair& pair, const Vector12& q) {
  const double ri = 0.5 * pair.di, rj = 0.5 * pair.dj, dt = 1e-3;
  const Eigen::Vector3d r = (pair.xj + q.segment<3>(6)) - (pair.xi + q.segment<3>(0));
  dynamics::ContactKinematics motion;
  motion.normal = r.normalized();
  motion.overlap = ri + rj - r.norm();
  // Velocities q/dt over the step dt, as the force loop forms them.
  const Eigen::Vector3d vi = q.segment<3>(0) / dt, wi = q.segment<3>(3) / dt;
  const Eigen::Vector3d vj = q.segment<3>(6) / dt, wj = q.segment<3>(9) / dt;
  motion.relative_velocity = vj - vi - (ri * wi + rj * wj).cross(motion.normal);
  motion.twist_angle = 0.5 * dt * (wi + wj).dot(motion.normal);
  motion.dt = dt;
  dynamics::ContactConstants constants;  // no damping: the elastic part is under test
  constants.contact_diameter = HertzMindlinLaw::contact_diameter(pair.di, pair.dj);
  constants.reduced_mass = 1.0;
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
  double spring_stiffness = 0.0;
  const dynamics::ContactForce contact = dynamics::contact_force(law, constants, motion, spring, spring_stiffness);
  EXPECT_FALSE(contact.sliding);
  const Eigen::Vector3d moment = motion.normal.cross(contact.force);
  Vector12 f;
  f << -contact.force, -ri * moment, contact.force, -rj * moment;
  return f;
}

Matrix12 network_stiffness(const HertzMindlinLaw& law, const Pair& pair) {
  network::Contact c;
  c.i = 0;
  c.j = 1;
  c.branch = pair.xj - pair.xi;
  c.normal = c.branch.normalized();
  c.overlap = 0.5 * (pair.di + pair.dj) - c.branch.norm();
  c.contact_diameter = HertzMindlinLaw::contact_diameter(pair.di, pair.dj);
  const network::RigidityBlock block = network::rigidity_block(c, 0.5 * pair.di, 0.5 * pair.dj);
  const network::ContactStiffness k = network::hertz_stiffness(law, c);
  const Eigen::Vector3d local(k.normal, k.tangential, k.tangential);
  return block.grains.transpose() * local.asDiagonal() * block.grains;
}

TEST(ContactKernel, EngineForceDerivativeIsTheNetworkStiffness) {
  Material material;
  material.friction = 0.5;
  const HertzMindlinLaw law(material);
  const double di = 1.0e-3, dj = 1.3e-3;
  // Overlap h = 1e-5 <D>: the stiffness from the rotation of F_N n (F_N / |r|, absent from
  // G^T K G by construction of the seed's method) is then ~ (2/3) h / |r| ~ 1e-5 of K_N.
  const double overlap = 1e-5 * 0.5 * (di + dj);
  const Eigen::Vector3d direction = Eigen::Vector3d(0.6, -0.35, 0.72).normalized();
  const Pair pair{Eigen::Vector3d(1e-3, 2e-3, -1e-3),
                  Eigen::Vector3d(1e-3, 2e-3, -1e-3) + (0.5 * (di + dj) - overlap) * direction, di, dj};
  const Matrix12 expected = network_stiffness(law, pair);
  // Rotation columns in units of the grain's radius, so that every column moves a contact
  // point by the same length.
  Vector12 unit = Vector12::Ones();
  unit.segment<3>(3).setConstant(2.0 / di);
  unit.segment<3>(9).setConstant(2.0 / dj);
  const double step = 1e-3 * overlap;
  Matrix12 measured;
  for (int k = 0; k < 12; ++k) {
    Vector12 q = Vector12::Zero();
    q[k] = step * unit[k];
    measured.col(k) = -(generalized_force(law, pair, q) - generalized_force(law, pair, -q)) / (2.0 * step * unit[k]);
  }
  const Matrix12 scale = unit.cwiseInverse().asDiagonal();
  const Matrix12 a = scale * measured * scale, b = scale * expected * scale;
  const double largest = b.cwiseAbs().maxCoeff();
  EXPECT_GT(largest, 0.0);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-4 * largest) << "measured\n" << a / largest << "\nexpected\n" << b / largest;
  // Normal and tangential parts separately: K_N and K_T along the branch and across it.
  const Eigen::Vector3d t = direction.unitOrthogonal();
  EXPECT_NEAR(direction.dot(measured.block<3, 3>(6, 6) * direction), law.respond(HertzMindlinLaw::contact_diameter(di, dj), overlap).normal_stiffness,
              1e-4 * largest);
  EXPECT_NEAR(t.dot(measured.block<3, 3>(6, 6) * t), law.respond(HertzMindlinLaw::contact_diameter(di, dj), overlap).tangential_stiffness,
              1e-4 * largest);
}

}  // namespace
}  // namespace granet
