#pragma once
// The simplified Hertz-Mindlin contact law of the seed (eqs. 1-3): the one contact kernel of
// granet. The DEM's force loop, its equilibrium check and the network's stiffnesses all call
// `respond`, so forces, stiffnesses and energies agree by construction.
//
//   F_N = (E~ sqrt(d) / 3) h^{3/2}        normal force for deflection (overlap) h
//   K_N = dF_N/dh = (E~ sqrt(d) / 2) h^{1/2}
//   K_T = alpha_T K_N,  alpha_T = (2 - 2 nu) / (2 - nu)
//   W   = integral of F_N dh = (2/5) F_N h
// with E~ = E / (1 - nu^2) and d = 2 D_i D_j / (D_i + D_j).
#include <cmath>

#include "granet/core/material.hpp"

namespace granet {

/// The law's answer for one contact at one overlap.
struct ContactResponse {
  double normal_force = 0.0;          ///< F_N [N]
  double normal_stiffness = 0.0;      ///< K_N = dF_N/dh [N/m]
  double tangential_stiffness = 0.0;  ///< K_T = alpha_T K_N [N/m]
  double energy = 0.0;                ///< elastic energy of the normal deflection, (2/5) F_N h [J]
};

/// Parameters of the law with its derived constants precomputed.
class HertzMindlinLaw {
public:
  explicit HertzMindlinLaw(const Material& material)
      : effective_modulus_(material.effective_modulus()),
        stiffness_ratio_(material.stiffness_ratio()),
        half_modulus_(0.5 * effective_modulus_),
        third_modulus_(effective_modulus_ / 3.0),
        friction(material.friction) {}

  /// d_ij of eq. (1).
  static double contact_diameter(double diameter_i, double diameter_j) {
    return 2.0 * diameter_i * diameter_j / (diameter_i + diameter_j);
  }

  /// F_N, K_N, K_T and the energy from one square root; all zero for h <= 0. Inline: it is
  /// the body of the DEM's force loop.
  ContactResponse respond(double contact_diameter, double overlap) const {
    ContactResponse r;
    if (!(overlap > 0.0)) return r;
    const double root = std::sqrt(contact_diameter * overlap);
    r.normal_stiffness = half_modulus_ * root;
    r.normal_force = third_modulus_ * root * overlap;
    r.tangential_stiffness = stiffness_ratio_ * r.normal_stiffness;
    r.energy = 0.4 * r.normal_force * overlap;
    return r;
  }

  /// F_N(h) [N]; zero for h <= 0.
  double normal_force(double contact_diameter, double overlap) const {
    return respond(contact_diameter, overlap).normal_force;
  }
  /// K_N(h) [N/m]; zero for h <= 0.
  double normal_stiffness(double contact_diameter, double overlap) const {
    return respond(contact_diameter, overlap).normal_stiffness;
  }
  /// K_T [N/m] for a given K_N (the linear variant of the law sets K_N itself).
  double tangential_stiffness(double normal_stiffness_value) const { return stiffness_ratio_ * normal_stiffness_value; }

  double effective_modulus() const { return effective_modulus_; }  ///< E~ [Pa]
  double stiffness_ratio() const { return stiffness_ratio_; }      ///< alpha_T

private:
  double effective_modulus_;
  double stiffness_ratio_;
  double half_modulus_;   ///< E~/2, the factor of K_N
  double third_modulus_;  ///< E~/3, the factor of F_N

public:
  double friction;  ///< mu; protocols change it during a run
};

}  // namespace granet
