// The estimates of the seed's Sec. VI.A on hand-built equilibrated lattices under anisotropic
// and isotropic stress: the direct sums (the definitions) against the moduli computation where
// they must be exact, and the closed forms against the direct sums. On these monodisperse Hertz
// networks without tangential forces the closed forms' only approximation is the branch length
// |r| = D - h replaced by D (the mean force from the pressure, eq. 15, and the lever arms
// (D_i + D_j)/2 of eq. 26); it enters with powers up to 2 (docs/moduli.md), hence the
// tolerance 3 h_max / D. Each on 1 and 2 ranks.
#include <gtest/gtest.h>

#include <cmath>

#include "estimate_evaluation.hpp"

namespace granet::solvers {
namespace {

constexpr double kDiameter = 1e-3;

/// A Bravais lattice of equal grains stretched along axis 1: every grain is an inversion centre
/// of its contacts, so it is in equilibrium with normal forces only; the overlaps of contacts
/// with and without an axial component differ, so sigma11 != sigma22 = sigma33.
/// Simple cubic: spacing D (1 - h_axial) along axis 1 and D (1 - h_lateral) across.
Packing tetragonal_simple_cubic(int n, double h_axial, double h_lateral) {
  Packing p;
  const double ax = kDiameter * (1 - h_axial), ay = kDiameter * (1 - h_lateral);
  p.cell = Cell::orthogonal(n * ax, n * ay, n * ay);
  std::int64_t id = 1;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        p.add_grain(id++, Eigen::Vector3d((x + 0.5) * ax, (y + 0.5) * ay, (z + 0.5) * ay), kDiameter);
  return p;
}

/// FCC: the 4 neighbours in the 23 plane at D (1 - h_lateral), the 8 with an axial component at
/// D (1 - h_axial). With h_lateral < 0 the 23-plane neighbours do not touch and the normals of
/// the 8 others tilt towards axis 1: fabric anisotropy on top of the force anisotropy.
Packing tetragonal_fcc(int n, double h_axial, double h_lateral) {
  Packing p;
  const double a = std::sqrt(2.0) * kDiameter * (1 - h_lateral);
  const double bond = kDiameter * (1 - h_axial);
  const double a1 = std::sqrt(4 * bond * bond - a * a);
  p.cell = Cell::orthogonal(n * a1, n * a, n * a);
  const Eigen::Vector3d basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::int64_t id = 1;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        for (const auto& b : basis) {
          const Eigen::Vector3d s = Eigen::Vector3d(x, y, z) + b + Eigen::Vector3d::Constant(0.25);
          p.add_grain(id++, Eigen::Vector3d(s[0] * a1, s[1] * a, s[2] * a), kDiameter);
        }
  return p;
}

using Evaluated = testing::EstimateEvaluation;
using testing::evaluate_estimates;

double relative_difference(const Matrix6& a, const Matrix6& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(Estimates, SimpleCubicUnderAnisotropicStressReussIsExact) {
  // Normal strains load only the contacts along their axis, without tangential displacement:
  // the response to delta sigma is the trial field delta F itself, so S_P^R = S_P.
  const double h_axial = 2e-4, h_lateral = 1e-4;
  const Evaluated e = evaluate_estimates(tetragonal_simple_cubic(4, h_axial, h_lateral));
  ASSERT_LT(e.state.k0, 0.5);  // (1/2)^{3/2} up to the branch lengths
  EXPECT_NEAR(e.direct.reuss_compliance / e.derived.proportional_compliance, 1.0, 1e-10);
  EXPECT_NEAR(e.full_compliance / e.derived.proportional_compliance, 1.0, 1e-10);
  // The closed form with the normalisation of the measured S_P; the printed eq. (37) would be
  // off by (sigma11 / P)^2 = 9 / (1 + 2 K0)^2, here about 2.
  EXPECT_NEAR(e.closed.proportional_compliance / e.direct.reuss_compliance, 1.0, 3 * h_axial);
  EXPECT_LT(relative_difference(e.direct.voigt, e.moduli.voigt), 1e-12);
  EXPECT_LT(relative_difference(e.closed.voigt, e.direct.voigt), 3 * h_axial) << e.closed.voigt << "\n\n"
                                                                              << e.direct.voigt;
}

/// The checks of any Bravais lattice of equal grains; returns the evaluation for more.
Evaluated check_bravais_lattice(const Packing& p, double h_max) {
  const Evaluated e = evaluate_estimates(p);
  // The Voigt tensor summed contact by contact is the assembled k / Omega.
  EXPECT_LT(relative_difference(e.direct.voigt, e.moduli.voigt), 1e-12);
  // A Bravais lattice relaxes by the affine field plus one rotation common to all grains (by
  // translation invariance), so C is exactly the Voigt tensor with the best common spin.
  EXPECT_LT(relative_difference(e.direct.voigt_common_spin, e.moduli.moduli), 1e-9);
  // The closed forms, eqs. (29)-(32), entry by entry, and B^V (eq. 34).
  EXPECT_LT(relative_difference(e.closed.voigt, e.direct.voigt), 3 * h_max);
  EXPECT_LT(relative_difference(e.closed.voigt_common_spin, e.direct.voigt_common_spin), 3 * h_max);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(e.closed.voigt_common_spin(k, k) / e.direct.voigt_common_spin(k, k), 1.0, 3 * h_max) << k;
  EXPECT_NEAR(e.closed.bulk / (e.moduli.voigt.topLeftCorner<3, 3>().sum() / 9), 1.0, 3 * h_max);
  // Reuss: the trial forces are self-equilibrated and give delta sigma, so S_P^R bounds the
  // true compliance of that increment from above; and its closed form, eq. (37) normalised.
  EXPECT_GT(e.direct.reuss_compliance, e.full_compliance * (1 - 1e-10));
  EXPECT_NEAR(e.closed.proportional_compliance / e.direct.reuss_compliance, 1.0, 3 * h_max);
  return e;
}

TEST(Estimates, FccWithFabricAnisotropyAgainstDirectSums) {
  // The 23-plane neighbours open: 8 equivalent contacts tilted towards axis 1, equal forces,
  // K0 = a^2 / (2 a1^2) from the fabric alone.
  const double h_axial = 2e-4;
  const Evaluated e = check_bravais_lattice(tetragonal_fcc(3, h_axial, -0.02), h_axial);
  ASSERT_LT(e.state.k0, 0.6);
  ASSERT_GT(e.state.c2, 0.1);
  // The spin lowers C55 = C66: the strains gamma31, gamma12 do not commute with the fabric.
  EXPECT_LT(e.direct.voigt_common_spin(4, 4), e.direct.voigt(4, 4) * (1 - 1e-2));
  // Equal forces and stiffnesses, branch vectors along the normals: an isotropic strain gives
  // dF proportional to F, so the Reuss trial field is the response and the bound is attained.
  EXPECT_NEAR(e.direct.reuss_compliance / e.full_compliance, 1.0, 1e-10);
  EXPECT_NEAR(e.full_compliance / e.derived.proportional_compliance, 1.0, 1e-10);
}

TEST(Estimates, FccWithForceAnisotropyAgainstDirectSums) {
  // All 12 neighbours touch, the 8 with an axial component twice as compressed: unequal forces
  // on tilted normals, so the response to delta sigma has tangential force increments and the
  // Reuss bound is strict.
  const double h_axial = 2e-4;
  const Evaluated e = check_bravais_lattice(tetragonal_fcc(3, h_axial, 1e-4), h_axial);
  ASSERT_LT(e.state.k0, 0.8);
  EXPECT_GT(e.direct.reuss_compliance, e.full_compliance * (1 + 1e-3));
  EXPECT_NEAR(e.full_compliance / e.derived.proportional_compliance, 1.0, 1e-10);
}

TEST(Estimates, IsotropicFccProportionalComplianceIsOneOverB) {
  // Isotropic increments of an isotropic FCC crystal are affine with uniform normal force
  // increments and no tangential ones: the trial field is the response, S_P^R = S_P = 1/B.
  const double h = 1e-4;
  const Evaluated e = check_bravais_lattice(tetragonal_fcc(3, h, h), h);
  EXPECT_NEAR(e.state.k0, 1.0, 1e-10);
  EXPECT_NEAR(e.derived.proportional_compliance * e.derived.bulk, 1.0, 1e-10);
  EXPECT_NEAR(e.direct.reuss_compliance / e.derived.proportional_compliance, 1.0, 1e-10);
  EXPECT_LT(relative_difference(e.direct.voigt_common_spin, e.direct.voigt), 1e-12);  // no spin in cubic symmetry
}

TEST(Estimates, StressFreeNetworkHasNoReussEstimate) {
  const Packing p = tetragonal_simple_cubic(3, -1e-4, -1e-4);  // no contacts
  const network::ContactNetwork net = network::build_contact_network(p);
  const network::StateSummary s = network::summarize(p, net);
  EXPECT_TRUE(std::isnan(direct_estimates(p, net, {}, s.stress).reuss_compliance));
  EXPECT_TRUE(std::isnan(closed_form_estimates(p, net, s).proportional_compliance));
}

}  // namespace
}  // namespace granet::solvers
