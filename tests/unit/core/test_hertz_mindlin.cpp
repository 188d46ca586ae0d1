#include <gtest/gtest.h>

#include <cmath>

#include "granet/core/error.hpp"
#include "granet/core/hertz_mindlin.hpp"

namespace granet {

TEST(HertzMindlin, ForceMatchesEquationOneForGlass) {
  const HertzMindlinLaw law(Material{});
  const double e_tilde = 70e9 / (1.0 - 0.09);
  EXPECT_DOUBLE_EQ(law.effective_modulus(), e_tilde);
  const double d = HertzMindlinLaw::contact_diameter(1e-3, 1.2e-3);
  EXPECT_DOUBLE_EQ(d, 2.0 * 1e-3 * 1.2e-3 / 2.2e-3);
  const double h = 1e-6;
  EXPECT_NEAR(law.normal_force(d, h), e_tilde * std::sqrt(d) / 3.0 * std::pow(h, 1.5), 1e-15 * law.normal_force(d, h));
  EXPECT_EQ(law.normal_force(d, -1e-9), 0.0);
}

TEST(HertzMindlin, StiffnessIsDerivativeOfForce) {
  const HertzMindlinLaw law(Material{});
  const double d = 1e-3;
  for (double h : {1e-8, 1e-7, 3e-6}) {
    const double step = 1e-4 * h;
    const double derivative = (law.normal_force(d, h + step) - law.normal_force(d, h - step)) / (2.0 * step);
    EXPECT_NEAR(law.normal_stiffness(d, h), derivative, 1e-7 * derivative) << "h = " << h;
  }
}

TEST(HertzMindlin, StiffnessFromForceForm) {
  // Second form of eq. (2): K_N = 3^{1/3}/2 E~^{2/3} d^{1/3} F_N^{1/3}.
  const HertzMindlinLaw law(Material{});
  const double d = 1.1e-3, h = 2e-7;
  const double f = law.normal_force(d, h);
  const double k = std::cbrt(3.0) / 2.0 * std::pow(law.effective_modulus(), 2.0 / 3.0) * std::cbrt(d) * std::cbrt(f);
  EXPECT_NEAR(law.normal_stiffness(d, h), k, 1e-12 * k);
}

TEST(HertzMindlin, TangentialRatio) {
  const HertzMindlinLaw law(Material{});
  EXPECT_DOUBLE_EQ(law.stiffness_ratio(), 1.4 / 1.7);
  EXPECT_DOUBLE_EQ(law.tangential_stiffness(2.0), 2.0 * 1.4 / 1.7);
}

TEST(Material, ValidateNamesTheParameter) {
  Material m;
  m.poisson_ratio = 0.5;
  try {
    m.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Poisson"), std::string::npos);
  }
  m = Material{};
  m.youngs_modulus = -1.0;
  EXPECT_THROW(m.validate(), InputError);
}

}  // namespace granet
