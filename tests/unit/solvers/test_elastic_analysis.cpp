#include <gtest/gtest.h>

#include "granet/solvers/elastic_analysis.hpp"

namespace granet::solvers {
namespace {

/// Isotropic tensor from Lame constants (Voigt, engineering shear).
Matrix6 isotropic(double lambda, double mu) {
  Matrix6 c = Matrix6::Zero();
  c.topLeftCorner<3, 3>().setConstant(lambda);
  for (int k = 0; k < 3; ++k) c(k, k) = lambda + 2 * mu;
  for (int k = 3; k < 6; ++k) c(k, k) = mu;
  return c;
}

TEST(ElasticAnalysis, IsotropicTensorGivesLameRelations) {
  const double lambda = 2e8, mu = 1.5e8;
  const TransverseModuli m = transversely_isotropic(isotropic(lambda, mu));
  EXPECT_DOUBLE_EQ(m.c11, lambda + 2 * mu);
  EXPECT_DOUBLE_EQ(m.c12, lambda);
  EXPECT_DOUBLE_EQ(m.c44, mu);
  EXPECT_DOUBLE_EQ(m.c55, mu);
  EXPECT_NEAR(m.deviation, 0.0, 1e-15);
  const DerivedModuli d = derive(m, 1.0, 1500.0);
  const double young = mu * (3 * lambda + 2 * mu) / (lambda + mu), poisson = lambda / (2 * (lambda + mu));
  EXPECT_NEAR(d.bulk, lambda + 2 * mu / 3, 1e-6);
  EXPECT_NEAR(d.young1, young, 1e-6 * young);
  EXPECT_NEAR(d.young2, young, 1e-6 * young);
  EXPECT_NEAR(d.poisson12, poisson, 1e-12);
  EXPECT_NEAR(d.poisson23, poisson, 1e-12);
  EXPECT_NEAR(d.proportional_compliance, 1.0 / d.bulk, 1e-12 / d.bulk);  // S_P = 1/B when K0 = 1
  EXPECT_NEAR(d.vp1, std::sqrt((lambda + 2 * mu) / 1500.0), 1e-9);
  EXPECT_NEAR(d.vs2, std::sqrt(mu / 1500.0), 1e-9);
}

TEST(ElasticAnalysis, TransverseIsotropyMatchesSeedEquations) {
  TransverseModuli m;
  m.c11 = 5e8;
  m.c22 = 3e8;
  m.c12 = 1.2e8;
  m.c23 = 1.0e8;
  m.c44 = 1.0e8;  // = (C22 - C23)/2, eq. (8)
  m.c55 = 1.4e8;
  const TransverseModuli back = transversely_isotropic(to_matrix(m));
  EXPECT_NEAR(back.deviation, 0.0, 1e-15);
  const DerivedModuli d = derive(back, 0.6, 1500.0);
  // Eq. (23).
  EXPECT_NEAR(d.poisson12, m.c12 / (m.c22 + m.c23), 1e-12);
  EXPECT_NEAR(d.poisson23, (m.c11 * m.c23 - m.c12 * m.c12) / (m.c11 * m.c22 - m.c12 * m.c12), 1e-12);
  // Eq. (36).
  const double sp = (1 - 4 * d.poisson12 * 0.6) / d.young1 + 2 * (1 - d.poisson23) * 0.36 / d.young2;
  EXPECT_NEAR(d.proportional_compliance, sp, 1e-12 * sp);
  EXPECT_NEAR(d.bulk, (m.c11 + 2 * m.c22 + 4 * m.c12 + 2 * m.c23) / 9, 1e-3);  // eq. (20)
}

TEST(ElasticAnalysis, DeviationMeasuresBrokenSymmetry) {
  Matrix6 c = isotropic(1e8, 1e8);
  c(1, 1) *= 1.02;
  c(0, 3) = c(3, 0) = 0.01 * c(0, 0);
  const TransverseModuli m = transversely_isotropic(c);
  EXPECT_NEAR(m.deviation, std::max(0.02 * 3e8, 3e6) / c.cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace granet::solvers
