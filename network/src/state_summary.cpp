#include "granet/network/state_summary.hpp"

#include <Eigen/Core>
#include <algorithm>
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
  EquilibriumShare share;
  if (network.is_part()) {
    share.home = &network.part.home;
    share.rattler = &network.is_rattler;
    share.sum = network.part.sum;
    share.max = network.part.max;
  }
  return measure_equilibrium(loads, {radius, mass, inertia, packing.velocity, packing.angular_velocity}, share);
}

/// f2 of eq. (12) (docs/info.md): F(|n1|) fitted by least squares as b0 + b2 P2(|n1|), the
/// leading terms of its Legendre expansion; then f2 = (1/4pi) \int F n1^2 d^2n - 1/3
/// = b0/3 + 2 b2/15 - 1/3. When all contacts share one |n1| the P2 term is not determined and
/// F is constant. The sums are centred (two passes) and taken over the ranks of `network`'s
/// parts (none for the whole network, or without one).
double fit_force_anisotropy(const std::vector<double>& normalised_force, const std::vector<double>& n1,
                            const ContactNetwork* network) {
  const auto sum = [network](double* values, int count) {
    if (network != nullptr) sum_over_parts(*network, values, count);
  };
  double totals[3] = {0.0, 0.0, 0.0};  // contacts, sum of P2, sum of F
  double extremes[2] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t c = 0; c < normalised_force.size(); ++c) {
    const double p2 = legendre2(n1[c]);
    totals[0] += 1.0;
    totals[1] += p2;
    totals[2] += normalised_force[c];
    extremes[0] = std::max(extremes[0], p2);
    extremes[1] = std::max(extremes[1], -p2);
  }
  sum(totals, 3);
  if (network != nullptr) max_over_parts(*network, extremes, 2);
  if (totals[0] == 0.0) return kNaN;
  const double mean_p2 = totals[1] / totals[0], mean_force = totals[2] / totals[0];
  if (std::max(extremes[0] - mean_p2, mean_p2 + extremes[1]) < 1e-12) return mean_force / 3.0 - 1.0 / 3.0;
  double moments[2] = {0.0, 0.0};  // sum (P2 - <P2>)^2, sum (P2 - <P2>)(F - <F>)
  for (std::size_t c = 0; c < normalised_force.size(); ++c) {
    const double dp = legendre2(n1[c]) - mean_p2;
    moments[0] += dp * dp;
    moments[1] += dp * (normalised_force[c] - mean_force);
  }
  sum(moments, 2);
  const double b2 = moments[1] / moments[0], b0 = mean_force - b2 * mean_p2;
  return b0 / 3.0 + 2.0 * b2 / 15.0 - 1.0 / 3.0;
}

}  // namespace

double first_order_k0(double c2, double f2) {
  const double x = c2 + f2;
  return (2.0 - 3.0 * x) / (2.0 + 6.0 * x);
}

double force_anisotropy(const std::vector<double>& normalised_force, const std::vector<double>& n1) {
  return fit_force_anisotropy(normalised_force, n1, nullptr);
}

StateSummary summarize(const Packing& packing, const ContactNetwork& network) {
  // Of a part of the network, every sum over contacts runs over the contacts it counts, every
  // sum over grains over its home grains, and each is summed over the ranks.
  StateSummary s;
  const std::size_t n = network.n_whole_grains(packing);
  s.n_grains = n;
  double counts[2] = {0.0, 0.0};  // geometric, backbone contacts
  for (std::size_t c = 0; c < network.contacts.size(); ++c) counts[0] += network.counts(c) ? 1.0 : 0.0;
  for (std::size_t c : network.backbone) counts[1] += network.counts(c) ? 1.0 : 0.0;
  sum_over_parts(network, counts, 2);
  s.n_geometric_contacts = static_cast<std::size_t>(counts[0]);
  s.n_backbone_contacts = static_cast<std::size_t>(counts[1]);
  s.n_rattlers = network.n_rattlers;
  s.n_stale_stored_contacts = network.n_stale_stored_contacts;
  s.volume = packing.cell.volume();
  s.coordination = 2.0 * static_cast<double>(s.n_backbone_contacts) / static_cast<double>(n);
  s.rattler_fraction = static_cast<double>(s.n_rattlers) / static_cast<double>(n);
  s.backbone_coordination = s.n_rattlers < n ? s.coordination / (1.0 - s.rattler_fraction) : kNaN;

  double grain_sums[3] = {0.0, 0.0, 0.0};  // solid volume, diameters, kinetic energy
  double &solid = grain_sums[0], &diameter_sum = grain_sums[1], &kinetic = grain_sums[2];
  for (std::size_t k = 0; k < packing.n_grains(); ++k) {
    if (!network.is_home(k)) continue;
    const double d = packing.diameter[k];
    const double mass = grain_mass(d, packing.material.density);
    solid += grain_volume(d);
    diameter_sum += d;
    kinetic += 0.5 * mass * packing.velocity[k].squaredNorm() +
               0.5 * grain_moment_of_inertia(mass, d) * packing.angular_velocity[k].squaredNorm();
  }
  sum_over_parts(network, grain_sums, 3);
  s.solid_fraction = solid / s.volume;
  s.mean_diameter = diameter_sum / static_cast<double>(n);
  s.kinetic_energy_per_grain = kinetic / static_cast<double>(n);

  // Stress, eq. (5), over every contact: sigma_ab = (1/Omega) sum F_a r_b; and its normal
  // forces' share, whose K0 eq. (13) describes: mobilised friction carries the rest of the
  // deviator.
  for (std::size_t c = 0; c < network.contacts.size(); ++c) {
    if (!network.counts(c)) continue;
    const Contact& contact = network.contacts[c];
    s.stress += network.force(c) * contact.branch.transpose();
    s.normal_stress += network.normal_force[c] * contact.normal * contact.branch.transpose();
  }
  sum_over_parts(network, s.stress.data(), 9);
  sum_over_parts(network, s.normal_stress.data(), 9);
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
  const std::size_t nb = s.n_backbone_contacts;
  if (nb == 0) {
    s.fabric.setConstant(kNaN);
    s.c2 = s.f2 = s.k0_first_order = s.mean_normal_force = s.mean_overlap = s.force_imbalance = s.torque_imbalance = s.kinetic_ratio = kNaN;
    return s;
  }
  std::vector<std::size_t> counted;
  counted.reserve(network.backbone.size());
  for (std::size_t c : network.backbone)
    if (network.counts(c)) counted.push_back(c);
  double sums[11] = {};  // the fabric's 9 entries, the normal forces, the overlaps
  Eigen::Map<Eigen::Matrix3d> fabric(sums);
  for (std::size_t c : counted) {
    const Contact& contact = network.contacts[c];
    fabric += contact.normal * contact.normal.transpose();
    sums[9] += network.normal_force[c];
    sums[10] += contact.overlap;
  }
  sum_over_parts(network, sums, 11);
  s.fabric = fabric / static_cast<double>(nb);
  s.c2 = s.fabric(0, 0) - 1.0 / 3.0;
  s.mean_normal_force = sums[9] / static_cast<double>(nb);
  s.mean_overlap = sums[10] / static_cast<double>(nb) / s.mean_diameter;
  std::vector<double> normalised(counted.size()), n1(counted.size());
  for (std::size_t b = 0; b < counted.size(); ++b) {
    normalised[b] = network.normal_force[counted[b]] / s.mean_normal_force;
    n1[b] = std::abs(network.contacts[counted[b]].normal[0]);
  }
  s.f2 = fit_force_anisotropy(normalised, n1, &network);
  s.k0_first_order = first_order_k0(s.c2, s.f2);

  const EquilibriumMeasures equilibrium = measure_network_equilibrium(packing, network);
  s.force_imbalance = equilibrium.force_imbalance;
  s.torque_imbalance = equilibrium.torque_imbalance;
  s.kinetic_ratio = equilibrium.kinetic_ratio;
  return s;
}

}  // namespace granet::network
