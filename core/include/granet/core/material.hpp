#pragma once
// The solid the grains are made of.

namespace granet {

/// Elastic and frictional properties of the grains, SI units. Defaults: glass.
struct Material {
  double youngs_modulus = 70e9;  ///< E [Pa]
  double poisson_ratio = 0.3;    ///< nu [-]
  double friction = 0.3;         ///< Coulomb coefficient mu [-]
  double density = 2500.0;       ///< rho [kg/m^3]

  /// E~ = E / (1 - nu^2), the modulus of the Hertz law (seed eq. 1).
  double effective_modulus() const { return youngs_modulus / (1.0 - poisson_ratio * poisson_ratio); }
  /// alpha_T = K_T / K_N = (2 - 2 nu) / (2 - nu) (seed eq. 3).
  double stiffness_ratio() const { return (2.0 - 2.0 * poisson_ratio) / (2.0 - poisson_ratio); }
  /// Throws InputError naming the parameter and its allowed range.
  void validate() const;
};

}  // namespace granet
