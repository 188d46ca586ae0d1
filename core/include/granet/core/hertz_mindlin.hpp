#pragma once
// The simplified Hertz-Mindlin contact law of the seed (eqs. 1-3). One implementation,
// shared by the DEM (forces) and the network (stiffnesses), so the two agree by construction.
//
//   F_N = (E~ sqrt(d) / 3) h^{3/2}        normal force for deflection (overlap) h
//   K_N = dF_N/dh = (E~ sqrt(d) / 2) h^{1/2}
//   K_T = alpha_T K_N,  alpha_T = (2 - 2 nu) / (2 - nu)
// with E~ = E / (1 - nu^2) and d = 2 D_i D_j / (D_i + D_j).
#include <cmath>

#include "granet/core/material.hpp"

namespace granet {

/// Parameters of the law with its derived constants precomputed.
struct HertzMindlinLaw {
  double effective_modulus;  ///< E~ [Pa]
  double stiffness_ratio;    ///< alpha_T
  double friction;           ///< mu

  explicit HertzMindlinLaw(const Material& material)
      : effective_modulus(material.effective_modulus()),
        stiffness_ratio(material.stiffness_ratio()),
        friction(material.friction) {}

  /// d_ij of eq. (1).
  static double contact_diameter(double diameter_i, double diameter_j) {
    return 2.0 * diameter_i * diameter_j / (diameter_i + diameter_j);
  }
  /// F_N(h) [N]; zero for h <= 0.
  double normal_force(double contact_diameter, double overlap) const {
    if (overlap <= 0.0) return 0.0;
    return effective_modulus * std::sqrt(contact_diameter) / 3.0 * overlap * std::sqrt(overlap);
  }
  /// K_N(h) [N/m]; zero for h <= 0.
  double normal_stiffness(double contact_diameter, double overlap) const {
    if (overlap <= 0.0) return 0.0;
    return 0.5 * effective_modulus * std::sqrt(contact_diameter * overlap);
  }
  /// K_T [N/m] for a given K_N.
  double tangential_stiffness(double normal_stiffness_value) const {
    return stiffness_ratio * normal_stiffness_value;
  }
};

}  // namespace granet
