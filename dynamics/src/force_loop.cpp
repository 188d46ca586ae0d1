// The engine's force loop: every pair of the neighbour list through the contact kernel
// (contact_force.hpp), the forces and torques summed onto the grains in pair order (so a run
// is bitwise reproducible), the stress and cell stiffness the piston needs, and Cundall's
// local damping.
#include <cmath>

#include "granet/dynamics/contact_force.hpp"
#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {

void Engine::compute_forces() {
  const std::size_t n = position_.size();
  for (std::size_t k = 0; k < n; ++k) {
    force_[k].setZero();
    torque_[k].setZero();
  }
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
  Eigen::Vector3d modulus = Eigen::Vector3d::Zero(), shear_modulus = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d& grad = velocity_gradient_;
  const bool deforming = !grad.isZero(0.0);
  // The cell stiffness only serves the piston of stress-controlled components.
  const bool need_modulus = control_.any_stress_controlled();
  ContactConstants constants;
  constants.normal_damping = parameters_.normal_damping;
  constants.tangential_damping = parameters_.tangential_damping;
  ContactKinematics motion;
  motion.dt = dt_;
  std::size_t sliding = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t i = pairs_[p].i, j = pairs_[p].j;
    const Eigen::Vector3i& image = pairs_[p].image;
    Eigen::Vector3d r = position_[j] - position_[i];
    if (image[0] | image[1] | image[2]) r += h_ * image.cast<double>();
    const double sum_radii = radius_[i] + radius_[j];
    const double distance2 = r.squaredNorm();
    if (distance2 >= sum_radii * sum_radii) {
      if (pair_stiffness_[p] != 0.0) {  // the contact just opened: it forgets its history
        pair_stiffness_[p] = 0.0;
        pair_normal_force_[p] = 0.0;
        pair_force_[p].setZero();
      }
      continue;
    }
    const double distance = std::sqrt(distance2);
    motion.normal = r * (1.0 / distance);
    motion.overlap = sum_radii - distance;
    // Lever arms R_i and R_j, as in the rigidity matrix (seed eq. A3), so that the DEM's
    // torque balance is the network's. (Arms to the mid-overlap point would differ by h/2,
    // which shifts torque balances by about (h/D)(F_T/F_N) z/2, the size of the equilibrium
    // threshold; the price is a relative velocity h |omega| under rigid rotation of a pair.)
    const double arm_i = radius_[i], arm_j = radius_[j];
    // Relative velocity of j with respect to i at the contact point, including the affine part
    // L r_ij of the cell's deformation (velocities are fluctuations about it).
    motion.relative_velocity = velocity_[j] - velocity_[i] - (arm_i * spin_[i] + arm_j * spin_[j]).cross(motion.normal);
    if (deforming) motion.relative_velocity.noalias() += grad * r;
    motion.twist_angle = 0.5 * dt_ * (spin_[i] + spin_[j]).dot(motion.normal);
    constants.contact_diameter = pair_diameter_[p];
    constants.reduced_mass = pair_reduced_mass_[p];
    const ContactForce contact = contact_force(law_, constants, motion, pair_force_[p], pair_stiffness_[p]);
    if (contact.sliding) ++sliding;
    pair_normal_force_[p] = contact.elastic.normal_force;
    force_[j] += contact.force;
    force_[i] -= contact.force;
    const Eigen::Vector3d moment = motion.normal.cross(contact.force);
    torque_[i] -= arm_i * moment;
    torque_[j] -= arm_j * moment;
    if (need_modulus) {  // the piston needs the stress and the cell stiffness at every step
      stress.noalias() += contact.force * r.transpose();
      // d sigma_aa / d eps_aa = sum K_N (n_a r_a)^2 / Omega and, for shear ab (eps_ab = eps_ba
      // together), 2 sum K_N (n_a r_b)^2 / Omega: the normal springs' share (docs/dynamics.md).
      const double k_n = contact.elastic.normal_stiffness;
      modulus += k_n * motion.normal.cwiseProduct(r).cwiseAbs2();
      for (int k = 0; k < 3; ++k) {
        const double arm = motion.normal[kShearAxes[k][0]] * r[kShearAxes[k][1]];
        shear_modulus[k] += 2.0 * k_n * arm * arm;
      }
    }
  }
  sliding_ = sliding;
  const double omega_volume = volume();
  if (need_modulus) {
    // Kinetic part of eq. (5), compressive like the contact part.
    for (std::size_t k = 0; k < n; ++k) stress.noalias() += mass_[k] * velocity_[k] * velocity_[k].transpose();
    stress_ = stress / omega_volume;
    stress_valid_ = true;
  } else {
    stress_valid_ = false;  // computed on demand by stress()
  }
  cell_modulus_ = modulus / omega_volume;
  cell_shear_modulus_ = shear_modulus / omega_volume;
  if (parameters_.local_damping > 0.0) {
    const double lambda = parameters_.local_damping;
    for (std::size_t k = 0; k < n; ++k)
      for (int a = 0; a < 3; ++a) {
        // Cundall's local damping: oppose the force where it accelerates the grain.
        const double v = velocity_[k][a] + 0.5 * dt_ * force_[k][a] * inverse_mass_[k];
        const double w = spin_[k][a] + 0.5 * dt_ * torque_[k][a] * inverse_inertia_[k];
        force_[k][a] -= lambda * std::abs(force_[k][a]) * (v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0));
        torque_[k][a] -= lambda * std::abs(torque_[k][a]) * (w > 0.0 ? 1.0 : (w < 0.0 ? -1.0 : 0.0));
      }
  }
}

}  // namespace granet::dynamics
