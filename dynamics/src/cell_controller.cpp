// The engine's cell controller: the velocity gradient of the periodic cell, imposed on the
// strain-rate-controlled components and driven by a damped piston equation on the
// stress-controlled ones, normal and shear alike (docs/dynamics.md).
#include <algorithm>
#include <cmath>

#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {
namespace {

/// One implicit step of the damped piston of a stress-controlled component: the rate L moves by
/// dt Omega (sigma - imposed) / (W l_a l_b), damped at `damping` of critical for the component's
/// current stiffness M (omega^2 = Omega M / (W l_a l_b)), and capped at `cap`.
double piston_rate(double rate, double error, double stiffness, double lengths2, double omega_volume, double mass,
                   double dt, double damping, double cap) {
  const double drive = omega_volume * error / (mass * lengths2);
  const double omega = std::sqrt(std::max(0.0, omega_volume * stiffness / (mass * lengths2)));
  return std::clamp((rate + dt * drive) / (1.0 + 2.0 * damping * omega * dt), -cap, cap);
}

}  // namespace

void Engine::update_cell_rate() {
  // Piston equation of the cell length l_a of a stress-controlled direction:
  //   W d2(l_a)/dt2 = A_a (sigma_aa - imposed) - damping, A_a = Omega / l_a,
  // i.e. dL_aa/dt = Omega (sigma_aa - imposed) / (W l_a^2) - 2 zeta omega_a L_aa, with
  // omega_a^2 = Omega M_a / (W l_a^2) from the cell's current stiffness M_a (eq. in docs).
  // A shear component ab moves L_ab = L_ba together by the same law with l_a l_b for l_a^2, so
  // the gradient stays symmetric: a compression-positive sigma_ab above its target relaxes as
  // a normal stress does.
  const double omega_volume = volume();
  const Eigen::Vector3d widths = Cell(h_, origin_).widths();
  const double zeta = parameters_.cell_damping;
  // Minimising, the cap is FIRE's (fire.hpp: a strain step, not the inertia number's rate),
  // whatever the inertia number: the rate cap of a fast assembly (I = 3e-2) times FIRE's long
  // steps (up to 10 dt_MD) is several of FIRE's strain steps, and a 20-grain gas blew up so.
  // dt_ is 0 only in compute_forces_without_history, which does not move the cell; the test
  // keeps the division safe should that change.
  const double cap = fire_.active && dt_ > 0.0 ? FireParameters::cell_step * reference_overlap_strain() / dt_
                                               : parameters_.max_strain_rate;
  for (int a = 0; a < 3; ++a) {
    if (!control_.stress_controlled(a)) {
      velocity_gradient_(a, a) = -control_.strain_rate(a, a);
      continue;
    }
    velocity_gradient_(a, a) =
        piston_rate(velocity_gradient_(a, a), stress()(a, a) - control_.stress[a], cell_modulus_[a], widths[a] * widths[a],
                    omega_volume, cell_mass_, dt_, zeta, cap);
  }
  for (int k = 0; k < 3; ++k) {
    const int a = kShearAxes[k][0], b = kShearAxes[k][1];
    if (!control_.shear_stress_controlled(k)) {
      velocity_gradient_(a, b) = -control_.strain_rate(a, b);
      velocity_gradient_(b, a) = -control_.strain_rate(b, a);
      continue;
    }
    const double symmetric = 0.5 * (velocity_gradient_(a, b) + velocity_gradient_(b, a));
    velocity_gradient_(a, b) = velocity_gradient_(b, a) =
        piston_rate(symmetric, stress()(a, b) - control_.shear_stress[k], cell_shear_modulus_[k], widths[a] * widths[b],
                    omega_volume, cell_mass_, dt_, zeta, cap);
  }
}

}  // namespace granet::dynamics
