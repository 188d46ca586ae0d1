#pragma once
// What the seed derives from the 6x6 moduli tensor of a transversely isotropic state (axis 1):
// the five moduli, bulk modulus, Young moduli and Poisson ratios, the proportional-load
// compliance, wave velocities and reduced moduli. Trilinos-free. Formulas: docs/moduli.md.
#include <Eigen/Core>

#include "granet/core/matrix6.hpp"

namespace granet::solvers {

/// The five independent moduli (plus C23) of transverse isotropy about axis 1, each the mean of
/// its equivalent measurements (seed Sec. IV.A): C22 ~ C33, C12 ~ C13, C55 ~ C66, and
/// C44 ~ (C22 - C23)/2 (eq. 8).
struct TransverseModuli {
  double c11 = 0, c22 = 0, c12 = 0, c23 = 0, c44 = 0, c55 = 0;
  /// Largest departure from transverse isotropy, relative to max |C_ij|: differences between
  /// entries that should be equal, and entries that should vanish.
  double deviation = 0;
};

TransverseModuli transversely_isotropic(const Matrix6& stiffness);
/// The TI tensor of eq. (7), with the shear entries C44, C55, C55 (Voigt, engineering shear).
Matrix6 to_matrix(const TransverseModuli& moduli);

struct DerivedModuli {
  double bulk = 0;              ///< B = (1/9) sum_{a,b<=3} C_ab (eq. 20)
  double young1 = 0, young2 = 0;  ///< E1, E2 (eq. 21)
  double poisson12 = 0, poisson23 = 0;  ///< nu12, nu23 (eqs. 21, 23)
  double proportional_compliance = 0;   ///< S_P = v^T M~ v, v = (1, K0, K0) (eq. 36, docs/seed-corrections.md item 5)
  double vp1 = 0, vp2 = 0, vs1 = 0, vs2 = 0;  ///< wave velocities (eq. 24) [m/s]
};

/// From the TI moduli, the stress ratio K0 and the density rho* = rho Phi (1 - x0).
DerivedModuli derive(const TransverseModuli& moduli, double k0, double effective_density);

}  // namespace granet::solvers
