// The engine's equilibrium report: the measures of docs/equilibrium.md (core's
// measure_equilibrium, which `granet info` uses too) over the contacts of the last step, with
// the forces of the contact kernel, and the error of each imposed stress.
#include <algorithm>
#include <cmath>
#include <limits>

#include "granet/core/equilibrium_measures.hpp"
#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {

EquilibriumReport Engine::equilibrium(const EquilibriumCriteria& criteria) const {
  // Static balance: the elastic contact forces only (viscous and Cundall damping forces vanish
  // at rest, but while grains still move they can mask an imbalance).
  std::vector<ContactLoad> loads;
  loads.reserve(pairs_.size());
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    if (pair_stiffness_[q] <= 0.0) continue;
    const std::size_t i = pairs_[q].i, j = pairs_[q].j;
    const Eigen::Vector3d r = position_[j] - position_[i] + h_ * pairs_[q].image.cast<double>();
    const double distance = r.norm();
    const ContactResponse elastic = law_.respond(pair_diameter_[q], radius_[i] + radius_[j] - distance);
    loads.push_back({i, j, r / distance, elastic.normal_force, pair_force_[q], elastic.energy});
  }
  const EquilibriumMeasures measures = measure_equilibrium(loads, {radius_, mass_, inertia_, velocity_, spin_});
  EquilibriumReport report;
  report.contacts = measures.contacts;
  report.force_carrying_grains = measures.force_carrying_grains;
  report.mean_normal_force = measures.mean_normal_force;
  report.force_imbalance = measures.force_imbalance;
  report.torque_imbalance = measures.torque_imbalance;
  report.kinetic_ratio = measures.kinetic_ratio;
  // Each imposed component relative to its target; a shear component (its target often 0)
  // relative to the mean imposed normal stress, or to the current pressure if none is imposed.
  const Eigen::Matrix3d& sigma = stress();
  double normal_scale = 0.0;
  int normals = 0;
  for (int a = 0; a < 3; ++a)
    if (control_.stress_controlled(a)) {
      normal_scale += std::abs(control_.stress[a]);
      ++normals;
    }
  normal_scale = normals ? normal_scale / normals : std::abs(sigma.trace()) / 3.0;
  for (int a = 0; a < 3; ++a) {
    if (!control_.stress_controlled(a)) continue;
    const double target = control_.stress[a];
    const double scale = target != 0.0 ? std::abs(target) : 1.0;
    report.stress_error = std::max(report.stress_error, std::abs(sigma(a, a) - target) / scale);
  }
  for (int k = 0; k < 3; ++k) {
    if (!control_.shear_stress_controlled(k)) continue;
    const double target = control_.shear_stress[k];
    const double scale = std::max({std::abs(target), normal_scale, std::numeric_limits<double>::min()});
    report.stress_error =
        std::max(report.stress_error, std::abs(sigma(kShearAxes[k][0], kShearAxes[k][1]) - target) / scale);
  }
  report.force_met = report.force_imbalance < criteria.force;
  report.torque_met = report.torque_imbalance < criteria.torque;
  report.stress_met = report.stress_error < criteria.stress;
  report.kinetic_met = report.kinetic_ratio < criteria.kinetic;
  return report;
}

}  // namespace granet::dynamics
