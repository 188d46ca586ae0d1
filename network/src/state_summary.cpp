#include "granet/network/state_summary.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace granet::network {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double legendre2(double x) { return 0.5 * (3.0 * x * x - 1.0); }

/// Net force and torque on every grain, from all of its contacts. The lever arm of grain i is
/// R_i n_ij and that of j is -R_j n_ij, as in the rigidity matrix (seed eq. A3).
void net_loads(const Packing& packing, const ContactNetwork& network, std::vector<Eigen::Vector3d>& force,
               std::vector<Eigen::Vector3d>& torque) {
  force.assign(packing.n_grains(), Eigen::Vector3d::Zero());
  torque.assign(packing.n_grains(), Eigen::Vector3d::Zero());
  for (std::size_t c = 0; c < network.contacts.size(); ++c) {
    const Contact& contact = network.contacts[c];
    const Eigen::Vector3d f = network.force(c);  // exerted by i on j
    force[contact.j] += f;
    force[contact.i] -= f;
    torque[contact.i] += (0.5 * packing.diameter[contact.i] * contact.normal).cross(-f);
    torque[contact.j] += (-0.5 * packing.diameter[contact.j] * contact.normal).cross(f);
  }
}

}  // namespace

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
    const double mass = packing.material.density * M_PI * d * d * d / 6.0;
    solid += M_PI * d * d * d / 6.0;
    diameter_sum += d;
    kinetic += 0.5 * mass * packing.velocity[k].squaredNorm() +
               0.5 * (mass * d * d / 10.0) * packing.angular_velocity[k].squaredNorm();
  }
  s.solid_fraction = solid / s.volume;
  s.mean_diameter = diameter_sum / static_cast<double>(n);
  s.kinetic_energy_per_grain = kinetic / static_cast<double>(n);

  // Stress, eq. (5), over every contact: sigma_ab = (1/Omega) sum F_a r_b.
  for (std::size_t c = 0; c < network.contacts.size(); ++c) {
    s.stress += network.force(c) * network.contacts[c].branch.transpose();
  }
  s.stress /= s.volume;
  s.pressure = s.stress.trace() / 3.0;
  s.k0 = s.stress(0, 0) != 0.0 ? 0.5 * (s.stress(1, 1) + s.stress(2, 2)) / s.stress(0, 0) : kNaN;
  s.stiffness_level = s.stress(0, 0) > 0.0 ? std::pow(packing.material.effective_modulus() / s.stress(0, 0), 2.0 / 3.0) : kNaN;

  // Fabric and force statistics over the force-carrying backbone.
  const std::size_t nb = network.backbone.size();
  if (nb == 0) {
    s.fabric.setConstant(kNaN);
    s.c2 = s.f2 = s.mean_normal_force = s.mean_overlap = s.force_imbalance = s.torque_imbalance = kNaN;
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

  std::vector<Eigen::Vector3d> force, torque;
  net_loads(packing, network, force, torque);
  double largest_force = 0.0, largest_torque = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (network.is_rattler[k]) continue;
    largest_force = std::max(largest_force, force[k].norm());
    largest_torque = std::max(largest_torque, torque[k].norm());
  }
  s.force_imbalance = largest_force / s.mean_normal_force;
  s.torque_imbalance = largest_torque / (s.mean_normal_force * s.mean_diameter);
  return s;
}

}  // namespace granet::network
