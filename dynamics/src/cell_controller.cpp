// The engine's cell controller: the velocity gradient of the periodic cell, imposed in the
// strain-rate-controlled directions and driven by a damped piston equation in the
// stress-controlled ones (docs/dynamics.md).
#include <algorithm>
#include <cmath>

#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {

void Engine::update_cell_rate() {
  // Piston equation of the cell length l_a of a stress-controlled direction:
  //   W d2(l_a)/dt2 = A_a (sigma_aa - imposed) - damping, A_a = Omega / l_a,
  // i.e. dL_aa/dt = Omega (sigma_aa - imposed) / (W l_a^2) - 2 zeta omega_a L_aa, with
  // omega_a^2 = Omega M_a / (W l_a^2) from the cell's current stiffness M_a (eq. in docs).
  const double omega_volume = volume();
  const Eigen::Vector3d widths = Cell(h_, origin_).widths();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b)
      if (a != b) velocity_gradient_(a, b) = -control_.strain_rate(a, b);
    if (!control_.stress_controlled(a)) {
      velocity_gradient_(a, a) = -control_.strain_rate(a, a);
      continue;
    }
    const double l2 = widths[a] * widths[a];
    const double drive = omega_volume * (stress()(a, a) - control_.stress[a]) / (cell_mass_ * l2);
    const double omega = std::sqrt(std::max(0.0, omega_volume * cell_modulus_[a] / (cell_mass_ * l2)));
    double rate = (velocity_gradient_(a, a) + dt_ * drive) / (1.0 + 2.0 * parameters_.cell_damping * omega * dt_);
    rate = std::clamp(rate, -parameters_.max_strain_rate, parameters_.max_strain_rate);
    velocity_gradient_(a, a) = rate;
  }
}

}  // namespace granet::dynamics
