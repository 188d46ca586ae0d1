#include "granet/solvers/elastic_analysis.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace granet::solvers {

TransverseModuli transversely_isotropic(const Matrix6& c) {
  TransverseModuli m;
  m.c11 = c(0, 0);
  m.c22 = 0.5 * (c(1, 1) + c(2, 2));
  m.c12 = 0.25 * (c(0, 1) + c(1, 0) + c(0, 2) + c(2, 0));
  m.c23 = 0.5 * (c(1, 2) + c(2, 1));
  m.c55 = 0.5 * (c(4, 4) + c(5, 5));
  m.c44 = 0.5 * (c(3, 3) + 0.5 * (m.c22 - m.c23));
  const double scale = c.cwiseAbs().maxCoeff();
  if (scale == 0.0) return m;
  double worst = std::max({std::abs(c(1, 1) - c(2, 2)), std::abs(c(0, 1) - c(0, 2)), std::abs(c(1, 0) - c(2, 0)),
                           std::abs(c(4, 4) - c(5, 5)), std::abs(c(3, 3) - 0.5 * (m.c22 - m.c23))});
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      const bool normal_block = a < 3 && b < 3;
      if (!normal_block && a != b) worst = std::max(worst, std::abs(c(a, b)));
    }
  m.deviation = worst / scale;
  return m;
}

Matrix6 to_matrix(const TransverseModuli& m) {
  Matrix6 c = Matrix6::Zero();
  c(0, 0) = m.c11;
  c(1, 1) = c(2, 2) = m.c22;
  c(0, 1) = c(1, 0) = c(0, 2) = c(2, 0) = m.c12;
  c(1, 2) = c(2, 1) = m.c23;
  c(3, 3) = m.c44;
  c(4, 4) = c(5, 5) = m.c55;
  return c;
}

DerivedModuli derive(const TransverseModuli& m, double k0, double effective_density) {
  DerivedModuli d;
  const Matrix6 c = to_matrix(m);
  d.bulk = c.topLeftCorner<3, 3>().sum() / 9.0;
  const Eigen::Matrix3d compliance = c.topLeftCorner<3, 3>().inverse();  // M~ of eq. (21)
  d.young1 = 1.0 / compliance(0, 0);
  d.young2 = 1.0 / compliance(1, 1);
  d.poisson12 = -compliance(0, 1) * d.young1;
  d.poisson23 = -compliance(1, 2) * d.young2;
  const Eigen::Vector3d v(1.0, k0, k0);
  d.proportional_compliance = v.dot(compliance * v);
  d.vp1 = std::sqrt(m.c11 / effective_density);
  d.vp2 = std::sqrt(m.c22 / effective_density);
  d.vs1 = std::sqrt(m.c55 / effective_density);
  d.vs2 = std::sqrt(m.c44 / effective_density);
  return d;
}

}  // namespace granet::solvers
