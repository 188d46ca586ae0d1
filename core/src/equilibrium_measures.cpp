#include "granet/core/equilibrium_measures.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "granet/core/error.hpp"
#include "granet/core/rattlers.hpp"

namespace granet {

EquilibriumMeasures measure_equilibrium(const std::vector<ContactLoad>& contacts, const GrainMotion& grains,
                                        const EquilibriumShare& share) {
  EquilibriumMeasures out;
  const std::size_t n = grains.radius.size();
  GRANET_ASSERT(grains.mass.size() == n && grains.moment_of_inertia.size() == n && grains.velocity.size() == n &&
                     grains.spin.size() == n,
                 "equilibrium measures: one radius, mass, moment of inertia, velocity and spin per grain");
  for (const ContactLoad& c : contacts)
    GRANET_ASSERT(c.i < n && c.j < n, "equilibrium measures: a contact names a grain beyond the " +
                                           std::to_string(n) + " grains");
  GRANET_ASSERT((share.home == nullptr || share.home->size() == n) && (share.rattler == nullptr || share.rattler->size() == n),
                "equilibrium measures: one home and one rattler flag per grain");
  const auto is_home = [&](std::size_t k) { return share.home == nullptr || (*share.home)[k]; };
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  edges.reserve(contacts.size());
  // `axis` holds a grain's first contact normal and is zeroed once a normal off that line is
  // seen: what remains is the axis of the unresisted spin of a grain whose normals are collinear.
  std::vector<Eigen::Vector3d> axis(n, Eigen::Vector3d::Zero());
  std::vector<bool> axis_set(n, false);
  auto see_normal = [&](std::size_t k, const Eigen::Vector3d& normal) {
    if (!axis_set[k]) {
      axis[k] = normal;
      axis_set[k] = true;
    } else if (axis[k].cross(normal).norm() > 1e-3) {
      axis[k].setZero();
    }
  };
  std::vector<Eigen::Vector3d> net_force(n, Eigen::Vector3d::Zero()), net_torque(n, Eigen::Vector3d::Zero());
  double sum_fn = 0.0, sum_energy = 0.0, counted = 0.0;
  for (const ContactLoad& c : contacts) {
    if (share.rattler == nullptr) edges.emplace_back(c.i, c.j);
    see_normal(c.i, c.normal);
    see_normal(c.j, c.normal);
    const Eigen::Vector3d force = c.normal_force * c.normal + c.tangential_force;
    const Eigen::Vector3d moment = c.normal.cross(force);
    net_force[c.j] += force;
    net_force[c.i] -= force;
    net_torque[c.i] -= grains.radius[c.i] * moment;
    net_torque[c.j] -= grains.radius[c.j] * moment;
    if (!is_home(std::min(c.i, c.j))) continue;  // counted by the rank of its lower grain
    sum_fn += c.normal_force;
    sum_energy += c.energy;
    counted += 1.0;
  }
  const std::vector<bool> rattler = share.rattler != nullptr ? *share.rattler : find_rattlers(n, edges);
  // The kinetic energy is that of the motion relative to the force-carrying grains' mean
  // velocity: a uniform translation of a periodic packing does not take it out of equilibrium,
  // and Cundall's damping, which does not conserve momentum, can leave one behind after the
  // forces have vanished (docs/equilibrium.md).
  // Sums over grains run over the home grains of a part, and over the parts.
  double motion[4] = {0.0, 0.0, 0.0, 0.0};  // momentum, mass
  for (std::size_t k = 0; k < n; ++k) {
    if (rattler[k] || !is_home(k)) continue;
    for (int d = 0; d < 3; ++d) motion[d] += grains.mass[k] * grains.velocity[k][d];
    motion[3] += grains.mass[k];
  }
  if (share.sum) share.sum(motion, 4);
  const Eigen::Vector3d drift =
      motion[3] > 0.0 ? Eigen::Vector3d(Eigen::Vector3d(motion[0], motion[1], motion[2]) / motion[3]) : Eigen::Vector3d::Zero();
  double carrying = 0.0, sum_diameter = 0.0, kinetic = 0.0, largest_force = 0.0, largest_torque = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    // A part's other grains: their contacts, which set the spin axis and net force, are elsewhere.
    if (rattler[k] || !is_home(k)) continue;
    carrying += 1.0;
    sum_diameter += 2.0 * grains.radius[k];
    const Eigen::Vector3d resisted_spin = grains.spin[k] - grains.spin[k].dot(axis[k]) * axis[k];
    kinetic += 0.5 * grains.mass[k] * (grains.velocity[k] - drift).squaredNorm() +
               0.5 * grains.moment_of_inertia[k] * resisted_spin.squaredNorm();
    largest_force = std::max(largest_force, net_force[k].norm());
    largest_torque = std::max(largest_torque, net_torque[k].norm());
  }
  if (share.sum) {
    double sums[6] = {counted, sum_fn, sum_energy, kinetic, carrying, sum_diameter};
    share.sum(sums, 6);
    counted = sums[0], sum_fn = sums[1], sum_energy = sums[2], kinetic = sums[3], carrying = sums[4];
    sum_diameter = sums[5];
  }
  out.force_carrying_grains = static_cast<std::size_t>(carrying);
  if (share.max) {
    double largest[2] = {largest_force, largest_torque};
    share.max(largest, 2);
    largest_force = largest[0], largest_torque = largest[1];
  }
  out.contacts = static_cast<std::size_t>(counted);
  if (out.contacts == 0 || out.force_carrying_grains == 0) {
    out.force_imbalance = out.torque_imbalance = out.kinetic_ratio = std::numeric_limits<double>::infinity();
    return out;
  }
  out.mean_normal_force = sum_fn / static_cast<double>(out.contacts);
  const double mean_diameter = sum_diameter / static_cast<double>(out.force_carrying_grains);
  out.force_imbalance = largest_force / out.mean_normal_force;
  out.torque_imbalance = largest_torque / (out.mean_normal_force * mean_diameter);
  const double energy_per_contact = sum_energy / static_cast<double>(out.contacts);
  out.kinetic_ratio = kinetic / static_cast<double>(out.force_carrying_grains) / energy_per_contact;
  return out;
}

}  // namespace granet
