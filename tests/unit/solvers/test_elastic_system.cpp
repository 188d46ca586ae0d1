// The stiffness matrix as assembled by granet: the rigidity blocks, and K~, L^T, k against
// K = G^T Kloc G formed by Tpetra's sparse matrix products, on 1 and 2 ranks.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>

#include <Eigen/Geometry>

#include "granet/network/matrix_export.hpp"
#include "lattice_factory.hpp"
#include "tpetra_dense.hpp"

namespace granet::network {
namespace {

TEST(RigidityBlock, FrameIsOrthonormalAndNormalRowHasNoRotation) {
  Contact c;
  c.normal = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  c.branch = 1e-3 * c.normal;
  const RigidityBlock g = rigidity_block(c, 0.6e-3, 0.4e-3);
  EXPECT_TRUE((g.frame * g.frame.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
  EXPECT_NEAR(g.frame.determinant(), 1.0, 1e-14);
  EXPECT_TRUE((g.grains.block<1, 3>(0, 3).isZero(1e-15)));  // rotations do not change the overlap
  EXPECT_TRUE((g.grains.block<1, 3>(0, 9).isZero(1e-15)));
}

TEST(RigidityBlock, RigidMotionsOfATouchingPairDoNotDeformTheContact) {
  // Zero overlap: R_i + R_j = |r|, so rigid translations and rotations are exact zero modes.
  Contact c;
  c.normal = Eigen::Vector3d(1, 2, 2).normalized();
  const double ri = 0.6, rj = 0.4;
  c.branch = (ri + rj) * c.normal;
  const RigidityBlock g = rigidity_block(c, ri, rj);
  const Eigen::Vector3d xi(0.1, 0.2, 0.3), xj = xi + c.branch;
  const Eigen::Vector3d t(0.3, -0.7, 0.2), w(-0.4, 0.1, 0.9);
  Eigen::Matrix<double, 12, 1> motion;
  motion << t + w.cross(xi), w, t + w.cross(xj), w;
  EXPECT_LT((g.grains * motion).norm(), 1e-14);
}

TEST(RigidityBlock, StrainColumnsAreEpsilonDotBranch) {
  const Eigen::Vector3d r(0.2, -0.3, 0.5);
  Eigen::Matrix<double, 6, 1> e;
  e << 1, 2, 3, 4, 5, 6;  // engineering shear: eps23 = 2, eps31 = 2.5, eps12 = 3
  Eigen::Matrix3d eps;
  eps << 1, 3, 2.5, 3, 2, 2, 2.5, 2, 3;
  EXPECT_TRUE((strain_columns(r) * e).isApprox(eps * r, 1e-15));
}

using testing::to_dense;

TEST(ElasticSystem, BlockAssemblyEqualsSparseProductOfGTransposeKlocG) {
  const auto comm = Tpetra::getDefaultComm();
  const Packing p = testing::perturbed_fcc(2, 1e-3, 2e-3, 0.01, 0.003, 11);
  const ContactNetwork net = build_contact_network(p);
  ASSERT_GT(net.backbone.size(), 100u);
  const ContactLawOptions hertz;
  AssemblyOptions no_ground;
  no_ground.ground = false;
  const ElasticSystem system = assemble_elastic_system(comm, p, net, hertz, no_ground);
  const RigidityMatrices matrices = build_rigidity_matrices(comm, p, net, hertz);
  const long m = static_cast<long>(system.dofs.n_dofs());
  const Eigen::MatrixXd k = to_dense(*matrices.stiffness, m + 6, m + 6);
  const Eigen::MatrixXd kt = to_dense(*system.k_tilde, m, m);
  const Eigen::MatrixXd lt = to_dense(*system.l_transpose, m);
  const double scale = k.cwiseAbs().maxCoeff();
  EXPECT_LT((k.topLeftCorner(m, m) - kt).cwiseAbs().maxCoeff(), 1e-13 * scale);
  EXPECT_LT((k.topRightCorner(m, 6) - lt).cwiseAbs().maxCoeff(), 1e-13 * scale);
  EXPECT_LT((k.bottomRightCorner(6, 6) - system.k_strain).cwiseAbs().maxCoeff(), 1e-13 * k.bottomRightCorner(6, 6).norm());
  EXPECT_LT((k - k.transpose()).cwiseAbs().maxCoeff(), 1e-13 * scale);
}

TEST(ElasticSystem, GroundingFixesOneGrainsTranslations) {
  const auto comm = Tpetra::getDefaultComm();
  const Packing p = testing::face_centred_cubic(2, 1e-3, 1e-3);
  const ContactNetwork net = build_contact_network(p);
  const ElasticSystem system = assemble_elastic_system(comm, p, net, ContactLawOptions{});
  const long m = static_cast<long>(system.dofs.n_dofs());
  const Eigen::MatrixXd kt = to_dense(*system.k_tilde, m, m);
  for (int r = 0; r < 3; ++r) {
    const long row = system.dofs.dof(system.dofs.grounded_node, r);
    EXPECT_GT(kt(row, row), 0.0);
    EXPECT_EQ((kt.row(row).array() != 0.0).count(), 1);
    EXPECT_EQ((kt.col(row).array() != 0.0).count(), 1);
  }
  EXPECT_EQ(system.n_two_coordinated, 0u);
}

}  // namespace
}  // namespace granet::network
