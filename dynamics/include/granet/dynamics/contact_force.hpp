#pragma once
// The force of one DEM contact over one step: the Hertz-Mindlin kernel of core/ (F_N, K_N,
// K_T from one square root), viscous damping, and the incremental tangential spring. Inline:
// it is the body of the engine's force loop. Tests differentiate it against the stiffness
// that network/ assembles for the same pair.
#include <cmath>

#include <Eigen/Core>

#include "granet/core/hertz_mindlin.hpp"
#include "granet/dynamics/tangential_law.hpp"

namespace granet::dynamics {

/// Where the two grains of a contact are and how they move relative to each other.
struct ContactKinematics {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();             ///< n_ij, from i to j
  double overlap = 0.0;                                          ///< h > 0 [m]
  Eigen::Vector3d relative_velocity = Eigen::Vector3d::Zero();  ///< of j relative to i at the contact [m/s]
  double twist_angle = 0.0;  ///< mean spin of the pair about n over the step [rad]
  double dt = 0.0;           ///< the step over which the tangential spring advances [s]
};

/// The contact's constants: d_ij of eq. (1), the reduced mass, the damping fractions.
struct ContactConstants {
  double contact_diameter = 0.0;    ///< [m]
  double reduced_mass = 0.0;        ///< m_i m_j / (m_i + m_j) [kg]
  double normal_damping = 0.0;      ///< fraction of critical
  double tangential_damping = 0.0;  ///< fraction of critical
  bool unloading_rescale = true;     ///< advance_tangential_force's rescale_on_unloading
};

struct ContactForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< by i on j: elastic and viscous [N]
  ContactResponse elastic;                          ///< F_N, K_N, K_T, energy of the overlap
  bool sliding = false;                             ///< the spring was capped at mu F_N
};

/// Whether contact_force reads ContactKinematics::relative_velocity and twist_angle: only for
/// friction or a damping. Without them (FIRE's frictionless stages) the force is F_N n alone,
/// and the force loop need not form them.
inline bool needs_relative_motion(const HertzMindlinLaw& law, const ContactConstants& constants) {
  return law.friction != 0.0 || constants.normal_damping != 0.0 || constants.tangential_damping != 0.0;
}

/// Advances the contact's tangential spring (`spring_force`, by i on j, and the K_T it was
/// last evaluated with, `spring_stiffness`; 0 for a new contact) over the step and returns the
/// contact force. The normal force is F_N minus the viscous term, never attractive.
inline ContactForce contact_force(const HertzMindlinLaw& law, const ContactConstants& constants,
                                  const ContactKinematics& motion, Eigen::Vector3d& spring_force,
                                  double& spring_stiffness) {
  ContactForce out;
  out.elastic = law.respond(constants.contact_diameter, motion.overlap);
  const double kn = out.elastic.normal_stiffness, kt = out.elastic.tangential_stiffness;
  const Eigen::Vector3d& normal = motion.normal;
  const Eigen::Vector3d& relative = motion.relative_velocity;
  const double normal_rate = relative.dot(normal);
  double fn = out.elastic.normal_force;
  // Undamped (FIRE's elastic forces, or no damping asked), the square root is not needed: the
  // term it would give is zero.
  if (constants.normal_damping != 0.0)
    fn -= 2.0 * constants.normal_damping * std::sqrt(constants.reduced_mass * kn) * normal_rate;
  if (fn < 0.0) fn = 0.0;  // no attraction, even while separating fast
  if (law.friction == 0.0) {
    // Frictionless: Coulomb's limit is zero, so the spring would be capped to zero at every
    // step; skip it (nearly all of DH's steps, DL's first stage). The spring's K_T is still
    // stored, as the capped spring's was: a nonzero K_T is what marks a pair as touching for
    // the engine (its export, stress, loads and opening test). It does not count as sliding:
    // it has no tangential force to cap.
    spring_force.setZero();
    spring_stiffness = kt;
    out.force = fn * normal;
  } else {
    out.sliding = advance_tangential_force(spring_force, spring_stiffness, normal, motion.twist_angle,
                                           relative * motion.dt, kt, law.friction * out.elastic.normal_force,
                                           constants.unloading_rescale);
    out.force = fn * normal + spring_force;
  }
  if (constants.tangential_damping > 0.0) {
    const Eigen::Vector3d tangential_rate = relative - normal_rate * normal;
    out.force -= constants.tangential_damping * 2.0 * std::sqrt(constants.reduced_mass * kt) * tangential_rate;
  }
  return out;
}

}  // namespace granet::dynamics
