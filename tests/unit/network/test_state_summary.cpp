#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "granet/core/hertz_mindlin.hpp"
#include "granet/network/state_summary.hpp"
#include "lattice_factory.hpp"

namespace granet::network {
namespace {

StateSummary summary_of(const Packing& p) { return summarize(p, build_contact_network(p)); }

constexpr double kDiameter = 1e-3;
constexpr double kRelativeOverlap = 1e-3;
/// The overlap h = D - |r| is a difference of numbers 1/kRelativeOverlap times larger, so
/// forces carry a relative round-off of about 1e3 * 2e-16; net forces of balanced grains
/// are that, times a few contacts.
constexpr double kRoundoff = 1e-11;

/// Hertz force of one contact between two grains of diameter D at overlap h = D * delta.
double contact_force(const Material& m) {
  return HertzMindlinLaw(m).normal_force(kDiameter, kDiameter * kRelativeOverlap);
}

TEST(StateSummary, SimpleCubicCrystal) {
  const Packing p = testing::simple_cubic(4, kDiameter, kRelativeOverlap);
  const StateSummary s = summary_of(p);
  const double a = kDiameter * (1 - kRelativeOverlap);
  const double f = contact_force(p.material);
  EXPECT_EQ(s.n_grains, 64u);
  EXPECT_EQ(s.n_backbone_contacts, 192u);
  EXPECT_DOUBLE_EQ(s.coordination, 6.0);
  EXPECT_DOUBLE_EQ(s.backbone_coordination, 6.0);
  EXPECT_DOUBLE_EQ(s.rattler_fraction, 0.0);
  EXPECT_NEAR(s.solid_fraction, M_PI / 6.0 * std::pow(kDiameter / a, 3), 1e-14);
  // sigma = F / a^2 on the diagonal: each grain carries one contact per axis of length a.
  const double sigma = f / (a * a);
  EXPECT_TRUE(s.stress.isApprox(sigma * Eigen::Matrix3d::Identity(), 1e-12)) << s.stress;
  EXPECT_NEAR(s.pressure, sigma, 1e-12 * sigma);
  EXPECT_NEAR(s.k0, 1.0, 1e-12);
  EXPECT_NEAR(s.stiffness_level, std::pow(p.material.effective_modulus() / sigma, 2.0 / 3.0), 1e-9);
  EXPECT_TRUE(s.fabric.isApprox(Eigen::Matrix3d::Identity() / 3.0, 1e-14));
  EXPECT_NEAR(s.c2, 0.0, 1e-14);
  EXPECT_NEAR(s.f2, 0.0, 1e-12);
  EXPECT_NEAR(s.mean_normal_force, f, 1e-12 * f);
  EXPECT_NEAR(s.mean_overlap, kRelativeOverlap, 1e-12);
  EXPECT_LT(s.force_imbalance, kRoundoff);
  EXPECT_LT(s.torque_imbalance, kRoundoff);
}

TEST(StateSummary, FaceCentredCubicCrystal) {
  const Packing p = testing::face_centred_cubic(3, kDiameter, kRelativeOverlap);
  const StateSummary s = summary_of(p);
  const double b = kDiameter * (1 - kRelativeOverlap);  // nearest-neighbour distance
  const double f = contact_force(p.material);
  EXPECT_EQ(s.n_grains, 108u);
  EXPECT_EQ(s.n_backbone_contacts, 648u);
  EXPECT_DOUBLE_EQ(s.coordination, 12.0);
  EXPECT_DOUBLE_EQ(s.backbone_coordination, 12.0);
  EXPECT_NEAR(s.solid_fraction, M_PI / (3.0 * std::sqrt(2.0)) * std::pow(kDiameter / b, 3), 1e-14);
  const double sigma = 2.0 * std::sqrt(2.0) * f / (b * b);
  EXPECT_TRUE(s.stress.isApprox(sigma * Eigen::Matrix3d::Identity(), 1e-12)) << s.stress;
  EXPECT_NEAR(s.k0, 1.0, 1e-12);
  EXPECT_TRUE(s.fabric.isApprox(Eigen::Matrix3d::Identity() / 3.0, 1e-14));
  EXPECT_NEAR(s.c2, 0.0, 1e-14);
  EXPECT_NEAR(s.f2, 0.0, 1e-12);
  EXPECT_LT(s.force_imbalance, kRoundoff);
}

TEST(StateSummary, PairIsTwoRattlersWithStress) {
  const Packing p = testing::pair(kDiameter, kRelativeOverlap, Eigen::Vector3d::UnitX());
  const StateSummary s = summary_of(p);
  EXPECT_EQ(s.n_geometric_contacts, 1u);
  EXPECT_EQ(s.n_backbone_contacts, 0u);
  EXPECT_EQ(s.n_rattlers, 2u);
  EXPECT_DOUBLE_EQ(s.coordination, 0.0);
  EXPECT_DOUBLE_EQ(s.rattler_fraction, 1.0);
  EXPECT_TRUE(std::isnan(s.backbone_coordination));
  EXPECT_TRUE(std::isnan(s.c2));
  EXPECT_TRUE(std::isnan(s.force_imbalance));
  const double b = kDiameter * (1 - kRelativeOverlap);
  const double sigma11 = contact_force(p.material) * b / p.cell.volume();
  EXPECT_NEAR(s.stress(0, 0), sigma11, 1e-12 * sigma11);
  EXPECT_NEAR(s.stress.norm(), sigma11, 1e-12 * sigma11);
  EXPECT_DOUBLE_EQ(s.k0, 0.0);
}

TEST(StateSummary, ChainIsTwoCoordinatedAndFullyAnisotropic) {
  const Packing p = testing::chain(8, kDiameter, kRelativeOverlap);
  const StateSummary s = summary_of(p);
  EXPECT_EQ(s.n_backbone_contacts, 8u);
  EXPECT_DOUBLE_EQ(s.coordination, 2.0);
  EXPECT_DOUBLE_EQ(s.backbone_coordination, 2.0);
  EXPECT_DOUBLE_EQ(s.rattler_fraction, 0.0);
  EXPECT_TRUE(s.fabric.isApprox(Eigen::Vector3d(1, 0, 0).asDiagonal().toDenseMatrix(), 1e-14));
  EXPECT_NEAR(s.c2, 2.0 / 3.0, 1e-14);
  EXPECT_NEAR(s.f2, 0.0, 1e-12);
  const double spacing = kDiameter * (1 - kRelativeOverlap);
  const double sigma11 = 8 * contact_force(p.material) * spacing / p.cell.volume();
  EXPECT_NEAR(s.stress(0, 0), sigma11, 1e-12 * sigma11);
  EXPECT_DOUBLE_EQ(s.stress(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(s.k0, 0.0);
  EXPECT_LT(s.force_imbalance, kRoundoff);
}

TEST(StateSummary, StoredTangentialForceEntersStressAndImbalance) {
  Packing p = testing::simple_cubic(3, kDiameter, kRelativeOverlap);
  const ContactNetwork plain = build_contact_network(p);
  // Pick a contact along axis 1 and give it a tangential force along axis 2.
  std::size_t along_x = 0;
  while (std::abs(plain.contacts[along_x].normal[0]) < 0.5) ++along_x;
  const Contact& c = plain.contacts[along_x];
  const double f = contact_force(p.material);
  const Eigen::Vector3d tangential(0, 0.1 * f, 0);
  p.has_contacts = true;
  p.contacts.push_back(StoredContact{c.i, c.j, c.image, Eigen::Vector3d::Zero(), f, tangential});
  const StateSummary s = summary_of(p);
  const double shear = tangential[1] * c.branch[0] / p.cell.volume();  // sigma_21 = F_2 r_1 / Omega
  EXPECT_NEAR(s.stress(1, 0), shear, 1e-9 * std::abs(shear));
  EXPECT_NEAR(s.stress(0, 1), 0.0, 1e-9 * std::abs(shear));
  EXPECT_NEAR(s.force_imbalance, 0.1, 1e-12);
  // Both grains feel torque R |F_T|; normalised by <F_N><D> that is 0.05.
  EXPECT_NEAR(s.torque_imbalance, 0.05, 1e-12);
}

TEST(StateSummary, TangentialForcesShiftK0ButNotItsNormalForcePart) {
  // An FCC crystal (isotropic, c2 = f2 = 0) with one oblique contact in the 1-2 plane given a
  // tangential force in that plane: its share of sigma11 is F_T1 r1 / Omega = 0.1 f b n1 n2 /
  // Omega, and sigma22 loses as much. The normal forces' stress stays the crystal's.
  Packing p = testing::face_centred_cubic(3, kDiameter, kRelativeOverlap);
  const ContactNetwork plain = build_contact_network(p);
  std::size_t oblique = 0;
  while (std::abs(plain.contacts[oblique].normal[2]) > 0.1) ++oblique;
  const Contact& c = plain.contacts[oblique];
  const double f = contact_force(p.material);
  const Eigen::Vector3d tangential = 0.1 * f * Eigen::Vector3d(c.normal[1], -c.normal[0], 0.0);
  ASSERT_NEAR(tangential.dot(c.normal), 0.0, 1e-12 * f);
  p.has_contacts = true;
  p.contacts.push_back(StoredContact{c.i, c.j, c.image, Eigen::Vector3d::Zero(), f, tangential});
  const StateSummary s = summary_of(p);
  const double b = kDiameter * (1 - kRelativeOverlap);
  const double sigma = 2.0 * std::sqrt(2.0) * f / (b * b);
  EXPECT_TRUE(s.normal_stress.isApprox(sigma * Eigen::Matrix3d::Identity(), 1e-12)) << s.normal_stress;
  EXPECT_NEAR(s.k0_normal_forces, 1.0, 1e-12);
  const double shift = 0.1 * f * c.branch.norm() * c.normal[0] * c.normal[1] / p.cell.volume();
  ASSERT_NEAR(std::abs(shift), 0.05 * f * b / p.cell.volume(), 1e-12 * sigma);
  EXPECT_NEAR(s.stress(0, 0), sigma + shift, 1e-12 * sigma);
  EXPECT_NEAR(s.stress(1, 1), sigma - shift, 1e-12 * sigma);
  EXPECT_NEAR(s.k0, (2.0 * sigma - shift) / (2.0 * (sigma + shift)), 1e-12);
  EXPECT_NEAR(s.k0_first_order, 1.0, 1e-12);  // c2 = f2 = 0
}

TEST(FirstOrderK0, ReproducesTheSeedsQuotedStates) {
  // docs/seed-corrections.md item 3: LLo (c2 = f2 = 0.04) 0.71 (quoted 0.72), DLo (0.08) 0.51.
  EXPECT_NEAR(first_order_k0(0.04, 0.04), 1.76 / 2.48, 1e-15);
  EXPECT_NEAR(first_order_k0(0.08, 0.08), 1.52 / 2.96, 1e-15);
  EXPECT_DOUBLE_EQ(first_order_k0(0.0, 0.0), 1.0);
}

TEST(ForceAnisotropy, RecoversTheSecondLegendreCoefficient) {
  // F(|n1|) = 1 + beta P2(|n1|) exactly: then f2 = (1/4pi) \int F n1^2 - 1/3 = 2 beta / 15.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double beta = 0.3;
  std::vector<double> force, n1;
  for (int k = 0; k < 500; ++k) {
    const double x = u(rng);
    n1.push_back(x);
    force.push_back(1.0 + beta * 0.5 * (3 * x * x - 1));
  }
  EXPECT_NEAR(force_anisotropy(force, n1), 2.0 * beta / 15.0, 1e-12);
}

}  // namespace
}  // namespace granet::network
