// FIRE 2.0 on the engine's velocity Verlet (fire.hpp): the power check at the start of a step,
// and the velocity mixing after its first half kick (Guenole et al. 2020, Sec. 2.2, with the
// half step back on an uphill step).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "granet/core/error.hpp"
#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {

void Engine::set_minimisation(bool on) {
  fire_ = FireState{};
  fire_.active = on;
  if (!on) dt_ = pending_dt_;
}

double Engine::power() const {
  double p = 0.0;
  for (std::size_t k = 0; k < position_.size(); ++k) p += force_[k].dot(velocity_[k]) + torque_[k].dot(spin_[k]);
  if (!control_.any_stress_controlled()) return p;
  // The cell: a stress-controlled component moves (L > 0 expands) downhill when sigma > sigma*;
  // a shear component counts twice (L_ab = L_ba).
  const Eigen::Matrix3d error = stress() - control_.imposed_stress();
  const double omega = volume();
  for (int a = 0; a < 3; ++a)
    if (control_.stress_controlled(a)) p += omega * error(a, a) * velocity_gradient_(a, a);
  for (int k = 0; k < 3; ++k)
    if (control_.shear_stress_controlled(k)) {
      const int a = kShearAxes[k][0], b = kShearAxes[k][1];
      p += 2.0 * omega * error(a, b) * velocity_gradient_(a, b);
    }
  return p;
}

void Engine::fire_check() {
  ++fire_.steps;
  // P = 0 (everything at rest, as at the start) counts as uphill, as in Guenole et al.
  if (power() > 0.0) {
    if (++fire_.downhill_steps > FireParameters::delay) {
      fire_.step_scale = std::min(fire_.step_scale * FireParameters::grow, FireParameters::largest_step);
      fire_.alpha *= FireParameters::alpha_shrink;
    }
    dt_ = fire_.step_scale * pending_fire_dt_;
    return;
  }
  ++fire_.uphill_steps;
  fire_.downhill_steps = 0;
  // Guenole's initial delay: the step does not shrink in the first N_delay steps.
  if (fire_.steps > FireParameters::delay)
    fire_.step_scale = std::max(fire_.step_scale * FireParameters::shrink, FireParameters::smallest_step);
  fire_.alpha = FireParameters::alpha_start;
  dt_ = fire_.step_scale * pending_fire_dt_;
  // Half a step (the new, shorter one, as LAMMPS' min_style fire does) back, then stop: the
  // grains (not the cell, whose step is at most FireParameters::cell_step of a contact's
  // overlap) return to about where the power changed sign.
  // The neighbour list follows at its next check.
  for (std::size_t k = 0; k < position_.size(); ++k) position_[k] -= 0.5 * dt_ * velocity_[k];
  for (auto& v : velocity_) v.setZero();
  for (auto& w : spin_) w.setZero();
  for (int a = 0; a < 3; ++a)
    if (control_.stress_controlled(a)) velocity_gradient_(a, a) = 0.0;
  for (int k = 0; k < 3; ++k)
    if (control_.shear_stress_controlled(k)) {
      const int a = kShearAxes[k][0], b = kShearAxes[k][1];
      velocity_gradient_(a, b) = velocity_gradient_(b, a) = 0.0;
    }
}

void Engine::limit_fire_displacement() {
  // LAMMPS' min_style fire does the same with its dmax: no grain moves more than a tenth of the
  // smallest radius in one step, whatever FIRE's step. The power test alone let a 30-grain gas
  // blow up under the overpressure, where the cell's share of the power, large and positive
  // while it compresses, hid the grains' uphill steps; a healthy run moves its grains by far
  // less (a tenth of a radius in 10 dt_MD is tens of m/s), so the limit only acts on one that
  // is going unstable. One that the limit would hold below FIRE's smallest step is not
  // recovering: it stops as the blow-up check stops the dynamics (whose radius test the limit
  // makes unreachable here), rather than creep on to the stage's step limit.
  double largest2 = 0.0;
  std::size_t fastest = 0;
  for (std::size_t k = 0; k < velocity_.size(); ++k)
    if (velocity_[k].squaredNorm() > largest2) {
      largest2 = velocity_[k].squaredNorm();
      fastest = k;
    }
  const double reach = FireParameters::largest_displacement * smallest_radius_;
  if (largest2 * dt_ * dt_ <= reach * reach) return;
  const double limited = reach / std::sqrt(largest2);
  if (limited < FireParameters::smallest_step * pending_fire_dt_) {
    char speed[32];
    std::snprintf(speed, sizeof speed, "%.3g", std::sqrt(largest2));
    throw NumericalError("the DEM blew up at step " + std::to_string(step_ + 1) + " while minimising: grain " +
                         std::to_string(template_.id[fastest]) + " moves at " + speed +
                         " m/s, a tenth of the smallest radius in less than FIRE's smallest step; try "
                         "--damped-dynamics");
  }
  dt_ = limited;
}

void Engine::fire_mix() {
  // v <- (1 - alpha) v + alpha |v| F/|F| over the grains' translations and rotations, each
  // in its own space (a torque is not a force).
  const auto mix = [this](std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3d>& f) {
    double v2 = 0.0, f2 = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) {
      v2 += v[k].squaredNorm();
      f2 += f[k].squaredNorm();
    }
    if (f2 <= 0.0) return;
    const double bend = fire_.alpha * std::sqrt(v2 / f2);
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = (1.0 - fire_.alpha) * v[k] + bend * f[k];
  };
  mix(velocity_, force_);
  mix(spin_, torque_);
}

}  // namespace granet::dynamics
