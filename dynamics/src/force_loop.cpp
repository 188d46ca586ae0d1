// The engine's force loop: every pair of the neighbour list through the contact kernel
// (contact_force.hpp), the forces and torques summed onto the grains in pair order (so a run
// is bitwise reproducible), the stress and cell stiffness the piston needs, and Cundall's
// local damping.
//
// Threads (EngineParameters::threads = T > 1): the pairs are cut into T fixed slices of equal
// length in list order; slice s sums its pairs, in order, into its own force, torque and cell
// accumulators (slice 0 into the grains' own), and the slices are then added grain by grain in
// slice order. Every sum therefore has a fixed order for a given T, whichever thread ran which
// slice: a run is bitwise reproducible at a fixed T, and T = 1 is the serial loop itself.
// Between thread counts the sums differ in round-off (docs/dynamics.md).
#include <cmath>

#include "granet/dynamics/contact_force.hpp"
#include "granet/dynamics/engine.hpp"
#include "slice_team.hpp"

namespace granet::dynamics {

namespace detail {
SliceTeamHandle::SliceTeamHandle() = default;
SliceTeamHandle::~SliceTeamHandle() = default;
SliceTeamHandle::SliceTeamHandle(const SliceTeamHandle&) {}
SliceTeamHandle& SliceTeamHandle::operator=(const SliceTeamHandle& other) {
  if (this != &other) team.reset();
  return *this;
}
SliceTeamHandle::SliceTeamHandle(SliceTeamHandle&&) noexcept = default;
SliceTeamHandle& SliceTeamHandle::operator=(SliceTeamHandle&&) noexcept = default;
}  // namespace detail

void Engine::allocate_threads() {
  threads_ = parameters_.resolved_threads(position_.size());
  slice_force_.assign(threads_ - 1, std::vector<Eigen::Vector3d>(position_.size()));
  slice_torque_.assign(threads_ - 1, std::vector<Eigen::Vector3d>(position_.size()));
  slice_sums_.assign(threads_, PairSums{});
  team_.team.reset();
}

void Engine::accumulate_pairs(std::size_t begin, std::size_t end, bool need_modulus, Eigen::Vector3d* force,
                              Eigen::Vector3d* torque, PairSums& slice_sums) {
  const std::size_t n = position_.size();
  for (std::size_t k = 0; k < n; ++k) {
    force[k].setZero();
    torque[k].setZero();
  }
  // Summed here and stored once at the end: the slices' PairSums lie side by side in memory,
  // and two threads adding into neighbouring ones at every contact kept a cache line moving
  // between the cores (a stress-controlled run on two threads was slower than on one).
  PairSums sums;
  const Eigen::Matrix3d& grad = velocity_gradient_;
  const bool deforming = !grad.isZero(0.0);
  ContactConstants constants;
  // FIRE's power test needs the elastic forces alone: with the viscous ones, F.v near the
  // minimum is the dissipation -c v^2, always negative, and FIRE would stop at every step.
  constants.normal_damping = fire_.active ? 0.0 : parameters_.normal_damping;
  constants.tangential_damping = fire_.active ? 0.0 : parameters_.tangential_damping;
  constants.unloading_rescale = parameters_.tangential_unloading_rescale;
  // Not formed, nor the grains' velocities and spins loaded, where the force does not read them.
  const bool kinematic = needs_relative_motion(law_, constants);
  ContactKinematics motion;
  motion.dt = dt_;
  for (std::size_t p = begin; p < end; ++p) {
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
    if (kinematic) {
      motion.relative_velocity = velocity_[j] - velocity_[i] - (arm_i * spin_[i] + arm_j * spin_[j]).cross(motion.normal);
      if (deforming) motion.relative_velocity.noalias() += grad * r;
      motion.twist_angle = 0.5 * dt_ * (spin_[i] + spin_[j]).dot(motion.normal);
    }
    constants.contact_diameter = pair_diameter_[p];
    constants.reduced_mass = pair_reduced_mass_[p];
    const ContactForce contact = contact_force(law_, constants, motion, pair_force_[p], pair_stiffness_[p]);
    if (contact.sliding) ++sums.sliding;
    pair_normal_force_[p] = contact.elastic.normal_force;
    force[j] += contact.force;
    force[i] -= contact.force;
    const Eigen::Vector3d moment = motion.normal.cross(contact.force);
    torque[i] -= arm_i * moment;
    torque[j] -= arm_j * moment;
    if (need_modulus) {  // the piston needs the stress and the cell stiffness at every step
      sums.stress.noalias() += contact.force * r.transpose();
      // d sigma_aa / d eps_aa = sum K_N (n_a r_a)^2 / Omega and, for shear ab (eps_ab = eps_ba
      // together), 2 sum K_N (n_a r_b)^2 / Omega: the normal springs' share (docs/dynamics.md).
      const double k_n = contact.elastic.normal_stiffness;
      sums.modulus += k_n * motion.normal.cwiseProduct(r).cwiseAbs2();
      for (int k = 0; k < 3; ++k) {
        const double arm = motion.normal[kShearAxes[k][0]] * r[kShearAxes[k][1]];
        sums.shear_modulus[k] += 2.0 * k_n * arm * arm;
      }
    }
  }
  slice_sums = sums;
}

void Engine::damp_locally(std::size_t k) {
  const double lambda = parameters_.local_damping;
  for (int a = 0; a < 3; ++a) {
    // Cundall's local damping: oppose the force where it accelerates the grain.
    const double v = velocity_[k][a] + 0.5 * dt_ * force_[k][a] * inverse_mass_[k];
    const double w = spin_[k][a] + 0.5 * dt_ * torque_[k][a] * inverse_inertia_[k];
    force_[k][a] -= lambda * std::abs(force_[k][a]) * (v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0));
    torque_[k][a] -= lambda * std::abs(torque_[k][a]) * (w > 0.0 ? 1.0 : (w < 0.0 ? -1.0 : 0.0));
  }
}

void Engine::compute_forces() {
  const std::size_t n = position_.size();
  // The cell stiffness only serves the piston of stress-controlled components.
  const bool need_modulus = control_.any_stress_controlled();
  // Not while minimising: FIRE's power test and mixing need the elastic forces.
  const bool damping = !fire_.active && parameters_.local_damping > 0.0;
  if (threads_ == 1) {
    accumulate_pairs(0, pairs_.size(), need_modulus, force_.data(), torque_.data(), slice_sums_[0]);
    if (damping)
      for (std::size_t k = 0; k < n; ++k) damp_locally(k);
  } else {
    // Slice s of the pairs into its own accumulators (slice 0 into the grains' own): the result
    // does not depend on which thread runs it.
    const std::size_t n_pairs = pairs_.size();
    if (!team_.team) team_.team = std::make_unique<detail::SliceTeam>(threads_ - 1);
    detail::SliceTeam& team = *team_.team;
    team.run(threads_, [&](std::size_t slice) {
      const std::size_t begin = n_pairs * slice / threads_, end = n_pairs * (slice + 1) / threads_;
      Eigen::Vector3d* force = slice == 0 ? force_.data() : slice_force_[slice - 1].data();
      Eigen::Vector3d* torque = slice == 0 ? torque_.data() : slice_torque_[slice - 1].data();
      accumulate_pairs(begin, end, need_modulus, force, torque, slice_sums_[slice]);
    });
    // Each grain's slices added in slice order, then its damping; grains in threads_ blocks.
    team.run(threads_, [&](std::size_t block) {
      const std::size_t end = n * (block + 1) / threads_;
      for (std::size_t k = n * block / threads_; k < end; ++k) {
        for (std::size_t s = 1; s < threads_; ++s) {
          force_[k] += slice_force_[s - 1][k];
          torque_[k] += slice_torque_[s - 1][k];
        }
        if (damping) damp_locally(k);
      }
    });
  }
  Eigen::Matrix3d stress = slice_sums_[0].stress;
  Eigen::Vector3d modulus = slice_sums_[0].modulus, shear_modulus = slice_sums_[0].shear_modulus;
  std::size_t sliding = slice_sums_[0].sliding;
  for (std::size_t s = 1; s < threads_; ++s) {
    stress += slice_sums_[s].stress;
    modulus += slice_sums_[s].modulus;
    shear_modulus += slice_sums_[s].shear_modulus;
    sliding += slice_sums_[s].sliding;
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
}

}  // namespace granet::dynamics
