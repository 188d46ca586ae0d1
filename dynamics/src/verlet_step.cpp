// The engine's time integration: velocity Verlet with the cell deforming homogeneously, the
// neighbour list rebuilt when stale, and the time step that follows the stiffest contact.
#include <algorithm>
#include <cmath>

#include "granet/core/grain_inertia.hpp"
#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {

double Engine::reference_overlap_strain() const {
  double reference = parameters_.reference_stress;
  if (reference <= 0.0) {
    reference = 1e4;
    for (int a = 0; a < 3; ++a)
      if (control_.stress_controlled(a)) reference = std::max(reference, control_.stress[a]);
  }
  return std::pow(reference / law_.effective_modulus(), 2.0 / 3.0);
}

void Engine::update_time_step() {
  // fraction * min sqrt(m*/K_N) over the contacts of the new list (and over a reference contact
  // between the smallest grains, so that a gas, without contacts, still gets a sensible step).
  const double d_small = 2.0 * smallest_radius_;
  // Overlap of a contact between small grains under the reference stress.
  const double h_reference = d_small * reference_overlap_strain();
  const double m_small = grain_mass(d_small, material_.density) / 2.0;
  double smallest2 = m_small / law_.normal_stiffness(d_small, h_reference);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t i = pairs_[p].i, j = pairs_[p].j;
    const Eigen::Vector3d r = position_[j] - position_[i] + h_ * pairs_[p].image.cast<double>();
    const double overlap = radius_[i] + radius_[j] - r.norm();
    if (overlap <= 0.0) continue;
    smallest2 = std::min(smallest2, pair_reduced_mass_[p] / law_.normal_stiffness(pair_diameter_[p], overlap));
  }
  pending_dt_ = parameters_.time_step_fraction * std::sqrt(smallest2);
  pending_fire_dt_ = FireParameters::md_step_fraction * std::sqrt(smallest2);
}

void Engine::refresh_time_step() {
  update_time_step();
  take_pending_time_step();
}

void Engine::take_pending_time_step() {
  // FIRE's step is a multiple of its own dt_MD (fire_check may change it at the next step).
  dt_ = fire_.active ? fire_.step_scale * pending_fire_dt_ : pending_dt_;
}

void Engine::kick(double half_step) {
  for (std::size_t k = 0; k < position_.size(); ++k) {
    velocity_[k] += half_step * inverse_mass_[k] * force_[k];
    spin_[k] += half_step * inverse_inertia_[k] * torque_[k];
  }
}

void Engine::step() {
  if (fire_.active) fire_check();
  kick(0.5 * dt_);
  if (fire_.active) {
    fire_mix();
    limit_fire_displacement();
  }
  update_cell_rate();
  // Drift: the cell deforms by F = I + L dt, the grains with it, plus their own motion.
  const Eigen::Matrix3d deformation = Eigen::Matrix3d::Identity() + dt_ * velocity_gradient_;
  h_ = deformation * h_;
  for (std::size_t k = 0; k < position_.size(); ++k)
    position_[k] = origin_ + deformation * (position_[k] - origin_) + dt_ * velocity_[k];
  strain_ -= 0.5 * dt_ * (velocity_gradient_ + velocity_gradient_.transpose());
  if (neighbours_stale()) {
    rebuild_neighbours(/*wrap=*/true);
    update_time_step();
    if (rebuild_hook_) {
      inside_rebuild_hook_ = true;
      rebuild_hook_(*this);
      inside_rebuild_hook_ = false;
    }
  }
  finish_step();
}

void Engine::finish_step() {
  compute_forces();
  check_blow_up();
  kick(0.5 * dt_);
  time_ += dt_;
  ++step_;
  take_pending_time_step();
}

void Engine::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step();
}

}  // namespace granet::dynamics
