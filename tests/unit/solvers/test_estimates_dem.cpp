// The estimates of the seed's Sec. VI.A on small DEM states, polydisperse and frictional:
// an isotropic DHi-like state and anisotropic ones (oedometric compression, and a triaxial
// stress with K0 = 1/2). The direct sums are the definitions; the closed forms add the
// seed's decoupling approximations, whose size on these states is stated with each check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "granet/dynamics/compression.hpp"
#include "granet/dynamics/preparation.hpp"
#include "granet/dynamics/relaxation.hpp"
#include "estimate_evaluation.hpp"

namespace granet::solvers {
namespace {

/// 100 grains of the DHi protocol at a fast assembly (seconds), equilibrated under 10 kPa.
const Packing& isotropic_state() {
  static const Packing packing = [] {
    dynamics::PreparationOptions o;
    o.state = "DHi";
    o.n = 100;
    o.seed = 3;
    o.inertia = 3e-2;
    const dynamics::PreparationResult r = dynamics::prepare(o);
    EXPECT_TRUE(r.converged);
    return r.state.packing;
  }();
  return packing;
}

/// The isotropic state compressed oedometrically to sigma1 = 100 kPa.
const Packing& oedometric_state() {
  static const Packing packing = [] {
    dynamics::CompressionOptions o;
    o.levels = {3e4, 1e5};
    const std::vector<dynamics::PathState> path = dynamics::oedometric_path(isotropic_state(), o);
    EXPECT_TRUE(path.back().converged);
    return path.back().state.packing;
  }();
  return packing;
}

/// The isotropic state brought to sigma = (2, 1, 1) x 10 kPa.
const Packing& triaxial_state() {
  static const Packing packing = [] {
    dynamics::Engine engine(isotropic_state(), dynamics::EngineParameters{},
                            dynamics::CellControl::triaxial(Eigen::Vector3d(2e4, 1e4, 1e4)));
    dynamics::RelaxationOptions options;
    options.max_steps = 2'000'000;
    EXPECT_TRUE(dynamics::relax(engine, options).converged);
    return engine.packing();
  }();
  return packing;
}

using Evaluated = testing::EstimateEvaluation;
using testing::evaluate_estimates;

/// The three states, named for the messages.
std::vector<std::pair<std::string, Evaluated>> all_states() {
  static const std::vector<std::pair<std::string, Evaluated>> states = {
      {"isotropic", evaluate_estimates(isotropic_state())},
      {"oedometric", evaluate_estimates(oedometric_state())},
      {"triaxial", evaluate_estimates(triaxial_state())}};
  return states;
}

TEST(EstimatesDem, StatesAreAnisotropicAsIntended) {
  const auto states = all_states();
  EXPECT_NEAR(states[0].second.state.k0, 1.0, 2e-3);
  EXPECT_LT(states[1].second.state.k0, 0.6);
  EXPECT_NEAR(states[2].second.state.k0, 0.5, 1e-3);
}

TEST(EstimatesDem, ReussEstimateBoundsTheComplianceAndMatchesItsClosedForm) {
  for (const auto& [name, e] : all_states()) {
    // The trial increments delta F_c are self-equilibrated (to the DEM's force tolerance 1e-4)
    // and give delta sigma: S_P^R bounds the compliance of that increment from above.
    EXPECT_GT(e.direct.reuss_compliance, e.full_compliance * (1 - 1e-3)) << name;
    // The TI reading of eq. (36) is the compliance of the full stress to sample noise.
    EXPECT_NEAR(e.full_compliance / e.derived.proportional_compliance, 1.0, 5e-3) << name;
    // Eq. (37) normalised by sigma11: exact for the Hertz law and r_T as in eq. (38), it
    // decouples d^{-1/3} from the forces and takes <F_N> from P with <D> in place of the
    // force-weighted branch length (eq. 15). With diameters within +-9 % of <D> each is below
    // 1 %, raised to the power 5/3 (measured: below 0.7 %).
    EXPECT_NEAR(e.closed.proportional_compliance / e.direct.reuss_compliance, 1.0, 0.02) << name;
  }
}

TEST(EstimatesDem, VoigtClosedFormsAgreeWithTheAssembledTensor) {
  for (const auto& [name, e] : all_states()) {
    // Eqs. (29)-(31) decouple d^{1/3} (D_i + D_j)^2 from f_N^{1/3} and the normals (eq. 28) and
    // take <F_N>^{1/3} from P: below 1 % each on +-9 % diameters (measured: below 0.6 %).
    // (The entries they set to zero, e.g. C14, are sample noise of up to 3 % of C11 here.)
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(e.closed.voigt(k, k) / e.moduli.voigt(k, k), 1.0, 0.015) << name << " C" << k + 1 << k + 1;
      EXPECT_NEAR(e.closed.voigt_common_spin(k, k) / e.direct.voigt_common_spin(k, k), 1.0, 0.015)
          << name << " spin C" << k + 1 << k + 1;
    }
    EXPECT_NEAR(e.closed.voigt(0, 1) / e.moduli.voigt(0, 1), 1.0, 0.015) << name;
    EXPECT_NEAR(e.closed.voigt(0, 2) / e.moduli.voigt(0, 2), 1.0, 0.015) << name;
    EXPECT_NEAR(e.closed.voigt(1, 2) / e.moduli.voigt(1, 2), 1.0, 0.015) << name;
    EXPECT_NEAR(e.closed.bulk / (e.moduli.voigt.topLeftCorner<3, 3>().sum() / 9), 1.0, 0.015) << name;
    // The common spin is one more trial field of the energy minimum: C <= C^V(spin) <= C^V.
    for (int k = 3; k < 6; ++k) {
      EXPECT_LE(e.moduli.moduli(k, k), e.direct.voigt_common_spin(k, k)) << name;
      EXPECT_LE(e.direct.voigt_common_spin(k, k), e.direct.voigt(k, k) * (1 + 1e-12)) << name;
    }
  }
}

TEST(EstimatesDem, ProportionalComplianceIsOneOverBInTheIsotropicState) {
  const Evaluated& e = all_states()[0].second;
  // S_P = v^T M v with v = (1, K0, K0); 1/B = 9 / (1^T C 1). By Cauchy-Schwarz they are equal
  // when 1 is an eigenvector of C, and differ at second order in the departure r of C 1 from
  // it; K0 - 1 enters at first order. Both are measured here and set the tolerance.
  const Eigen::Vector3d c1 = e.moduli.moduli.topLeftCorner<3, 3>() * Eigen::Vector3d::Ones();
  const double r = (c1.array() - c1.mean()).abs().maxCoeff() / c1.mean();
  const double tolerance = 2 * r * r + 4 * std::abs(e.state.k0 - 1);
  ASSERT_LT(tolerance, 0.01);
  EXPECT_NEAR(e.derived.proportional_compliance * e.derived.bulk, 1.0, tolerance);
}

TEST(EstimatesDem, StressRatioOfEquation13IsThatOfTheNormalForces) {
  for (const auto& [name, e] : all_states()) {
    // Eq. (13) (docs/seed-corrections.md item 3) is the first-order expansion, in c2 + f2 ~ 0.14, of the normal forces'
    // stress ratio: the rest is second order, (c2 + f2)^2 times a coefficient of order one. With
    // the shear stresses relaxed (docs/dynamics.md) these states measure 0.037 and 0.028 at
    // (c2 + f2)^2 = 0.018 and 0.013, a coefficient of 2; the bound allows 3. An error of first
    // order (a wrong coefficient in eq. 13) would be c2 + f2 itself, 0.11-0.14.
    const double second_order = std::pow(e.state.c2 + e.state.f2, 2);
    EXPECT_NEAR(e.closed.k0_first_order, e.state.k0_normal_forces, std::max(0.02, 3.0 * second_order))
        << name << ": c2 " << e.state.c2 << ", f2 " << e.state.f2;
  }
  // Mobilised friction carries part of the deviator, so the whole stress is more anisotropic
  // than its normal-force part, which eq. (13) describes.
  for (int k = 1; k < 3; ++k) EXPECT_LT(all_states()[k].second.state.k0, all_states()[k].second.state.k0_normal_forces - 0.03);
}

}  // namespace
}  // namespace granet::solvers
