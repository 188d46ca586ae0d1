#include "granet/network/state_summary.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "granet/core/equilibrium_measures.hpp"
#include "granet/core/grain_inertia.hpp"
#include "granet/core/hertz_mindlin.hpp"

namespace granet::network {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double legendre2(double x) { return 0.5 * (3.0 * x * x - 1.0); }

/// The equilibrium measures of docs/equilibrium.md over every contact of the network, with
/// the forces the network holds (Hertz F_N from the overlaps, the stored F_T).
EquilibriumMeasures measure_network_equilibrium(const Packing& packing, const ContactNetwork& network) {
  const HertzMindlinLaw law(packing.material);
  std::vector<ContactLoad> loads(network.contacts.size());
  for (std::size_t c = 0; c < loads.size(); ++c) {
    const Contact& contact = network.contacts[c];
    loads[c] = {contact.i, contact.j, contact.normal, network.normal_force[c], network.tangential_force[c],
                law.respond(contact.contact_diameter, contact.overlap).energy};
  }
  const std::size_t n = packing.n_grains();
  std::vector<double> radius(n), mass(n), inertia(n);
  for (std::size_t k = 0; k < n; ++k) {
    radius[k] = 0.5 * packing.diameter[k];
    mass[k] = grain_mass(packing.diameter[k], packing.material.density);
    inertia[k] = grain_moment_of_inertia(mass[k], packing.diameter[k]);
  }
  return measure_equilibrium(loads, {radius, mass, inertia, packing.velocity, packing.angular_velocity});
}

}  // namespace

double first_order_k0(double c2, double f2) {
  const double x = c2 + f2;
  return (2.0 - 3.0 * x) / (2.0 + 6.0 * x);
}

double force_anisotropy(const std::vector<double>& normalised_force, const std::vector<double>& n1) {
  // F(|n1|) is fitted by least squares as b0 + b2 P2(|n1|), the leading terms of its
  // Legendre expansion; then f2 = (1/4pi) \int F n1^2 d^2n - 1/3 = b0/3 + 2 b2/15 - 1/3.
  // When all contacts share one |n1| the P2 term is not determined and F is constant.
  const std::size_t m = normalised_force.size();
  if (m == 0) return kNaN;
  Eigen::MatrixXd design(m, 2);
  Eigen::VectorXd target(m);
  for (std::size_t c = 0; c < m; ++c) {
    design(c, 0) = 1.0;
    design(c, 1) = legendre2(n1[c]);
    target[c] = normalised_force[c];
  }
  const Eigen::VectorXd p2 = design.col(1);
  const double spread = (p2.array() - p2.mean()).abs().maxCoeff();
  if (spread < 1e-12) return target.mean() / 3.0 - 1.0 / 3.0;
  const Eigen::Vector2d b = design.colPivHouseholderQr().solve(target);
  return b[0] / 3.0 + 2.0 * b[1] / 15.0 - 1.0 / 3.0;
}

StateSummary summarize(const Packing& packing, const ContactNetwork& network) {
  StateSummary s;
  const std::size_t n = packing.n_grains();
  s.n_grains = n;
  s.n_geometric_contacts = network.contacts.size();
  s.n_backbone_contacts = network.backbone.size();
  s.n_rattlers = network.n_rattlers;
  s.n_stale_stored_contacts = network.n_stale_stored_contacts;
  s.volume = packing.cell.volume();
  s.coordination = 2.0 * static_cast<double>(s.n_backbone_contacts) / static_cast<double>(n);
  s.rattler_fraction = static_cast<double>(s.n_rattlers) / static_cast<double>(n);
  s.backbone_coordination = s.n_rattlers < n ? s.coordination / (1.0 - s.rattler_fraction) : kNaN;

  double solid = 0.0, diameter_sum = 0.0, kinetic = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = packing.diameter[k];
    const double mass = grain_mass(d, packing.material.density);
    solid += grain_volume(d);
    diameter_sum += d;
    kinetic += 0.5 * mass * packing.velocity[k].squaredNorm() +
               0.5 * grain_moment_of_inertia(mass, d) * packing.angular_velocity[k].squaredNorm();
  }
  s.solid_fraction = solid / s.volume;
  s.mean_diameter = diameter_sum / static_cast<double>(n);
  s.kinetic_energy_per_grain = kinetic / static_cast<double>(n);

  // Stress, eq. (5), over every contact: sigma_ab = (1/Omega) sum F_a r_b; and its normal
  // forces' share, whose K0 eq. (13) describes: mobilised friction carries the rest of the
  // deviator.
  for (std::size_t c = 0; c < network.contacts.size(); ++c) {
    const Contact& contact = network.contacts[c];
    s.stress += network.force(c) * contact.branch.transpose();
    s.normal_stress += network.normal_force[c] * contact.normal * contact.branch.transpose();
  }
  s.stress /= s.volume;
  s.normal_stress /= s.volume;
  s.pressure = s.stress.trace() / 3.0;
  const auto k0_of = [](const Eigen::Matrix3d& m) {
    return m(0, 0) != 0.0 ? 0.5 * (m(1, 1) + m(2, 2)) / m(0, 0) : kNaN;
  };
  s.k0 = k0_of(s.stress);
  s.k0_normal_forces = k0_of(s.normal_stress);
  s.stiffness_level = s.stress(0, 0) > 0.0 ? std::pow(packing.material.effective_modulus() / s.stress(0, 0), 2.0 / 3.0) : kNaN;

  // Fabric and force statistics over the force-carrying backbone.
  const std::size_t nb = network.backbone.size();
  if (nb == 0) {
    s.fabric.setConstant(kNaN);
    s.c2 = s.f2 = s.k0_first_order = s.mean_normal_force = s.mean_overlap = s.force_imbalance = s.torque_imbalance = s.kinetic_ratio = kNaN;
    return s;
  }
  double force_sum = 0.0, overlap_sum = 0.0;
  for (std::size_t c : network.backbone) {
    const Contact& contact = network.contacts[c];
    s.fabric += contact.normal * contact.normal.transpose();
    force_sum += network.normal_force[c];
    overlap_sum += contact.overlap;
  }
  s.fabric /= static_cast<double>(nb);
  s.c2 = s.fabric(0, 0) - 1.0 / 3.0;
  s.mean_normal_force = force_sum / static_cast<double>(nb);
  s.mean_overlap = overlap_sum / static_cast<double>(nb) / s.mean_diameter;
  std::vector<double> normalised(nb), n1(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t c = network.backbone[b];
    normalised[b] = network.normal_force[c] / s.mean_normal_force;
    n1[b] = std::abs(network.contacts[c].normal[0]);
  }
  s.f2 = force_anisotropy(normalised, n1);
  s.k0_first_order = first_order_k0(s.c2, s.f2);

  const EquilibriumMeasures equilibrium = measure_network_equilibrium(packing, network);
  s.force_imbalance = equilibrium.force_imbalance;
  s.torque_imbalance = equilibrium.torque_imbalance;
  s.kinetic_ratio = equilibrium.kinetic_ratio;
  return s;
}

}  // namespace granet::network
