#include "granet/network/physical_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granet::network {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Passed when `value` is finite and below `limit` (the DEM's criteria are strict too).
PhysicalCheck below(const char* name, double value, double limit, const std::string& advice) {
  PhysicalCheck check{name, std::isfinite(value) && value < limit, true, value, limit, ""};
  if (!check.passed) check.advice = advice;
  return check;
}

/// max over force-carrying grains of (|sum F_N n| - mu sum F_N) / <F_N>, at least 0: how far the
/// normal forces alone are from a balance that tangential forces within Coulomb's limit could
/// restore.
double coulomb_bound_imbalance(const ContactNetwork& network, std::size_t n_grains, double friction) {
  // Of a part: the home grains' balances (their contacts are all here), the counted contacts'
  // forces, over the ranks.
  std::vector<Eigen::Vector3d> net(n_grains, Eigen::Vector3d::Zero());
  std::vector<double> total(n_grains, 0.0);
  double sums[2] = {0.0, 0.0};  // contacts, normal forces
  for (std::size_t c = 0; c < network.contacts.size(); ++c) {
    const Contact& contact = network.contacts[c];
    const double fn = network.normal_force[c];
    net[contact.j] += fn * contact.normal;
    net[contact.i] -= fn * contact.normal;
    total[contact.i] += fn;
    total[contact.j] += fn;
    if (!network.counts(c)) continue;
    sums[0] += 1.0;
    sums[1] += fn;
  }
  sum_over_parts(network, sums, 2);
  double largest = 0.0;
  for (std::size_t k = 0; k < n_grains; ++k)
    if (!network.is_rattler[k] && network.is_home(k)) largest = std::max(largest, net[k].norm() - friction * total[k]);
  max_over_parts(network, &largest, 1);
  if (sums[0] == 0.0) return std::numeric_limits<double>::infinity();
  return std::max(0.0, largest) / (sums[1] / sums[0]);
}

}  // namespace

std::vector<PhysicalCheck> check_physics(const Packing& packing, const ContactNetwork& network,
                                         const StateSummary& summary, const StateRecord& record,
                                         CheckLimits limits) {
  if (std::isfinite(record.force_criterion)) limits.force_imbalance = record.force_criterion;
  if (std::isfinite(record.torque_criterion)) limits.torque_imbalance = record.torque_criterion;
  std::vector<PhysicalCheck> checks;
  // Phi counts whole sphere volumes: spheres overlapping by <h> pack up to 0.7405 / (1 - <h>/<D>)^3
  // (a crystal compressed uniformly), so a compressed near-crystal is no failure.
  // The allowance stops at the largest mean overlap Hertz allows: beyond it mean_overlap fails.
  const bool no_backbone = summary.n_backbone_contacts == 0;  // of the whole network, not of a part
  const double overlap = no_backbone ? 0.0 : std::clamp(summary.mean_overlap, 0.0, limits.mean_overlap);
  const double densest = limits.solid_fraction / std::pow(1.0 - overlap, 3);
  // Diameters twice too large (a radius column holding diameters) multiply Phi by 8.
  const bool doubled = summary.solid_fraction / 8.0 > 0.3 && summary.solid_fraction / 8.0 <= densest;
  checks.push_back(below("solid_fraction", summary.solid_fraction, densest,
                         doubled ? "no sphere packing is denser than 0.7405; Phi / 8 would be plausible: are the "
                                   "diameters twice too large (a radius column holding diameters)?"
                                 : "no sphere packing is denser than 0.7405: check the diameters and the cell"));
  double largest = 0.0;
  for (const Contact& c : network.contacts) largest = std::max(largest, c.overlap);
  max_over_parts(network, &largest, 1);
  const std::string overlap_advice =
      "Hertz's law is meant for overlaps of a few percent of the diameter at most: relax the packing under a "
      "lower stress, or check the diameters (radius and diameter swapped?)";
  checks.push_back(below("max_overlap", summary.n_geometric_contacts == 0 ? 0.0 : largest / summary.mean_diameter,
                         limits.max_overlap, overlap_advice));
  checks.push_back(below("mean_overlap", no_backbone ? 0.0 : summary.mean_overlap, limits.mean_overlap,
                         overlap_advice));
  const std::string balance_advice =
      no_backbone
          ? "no force-carrying contacts"
          : "the packing is not in static equilibrium, and the stiffness-matrix moduli describe an equilibrated "
            "state: relax it first (granet relax)";
  const bool forces_known = packing.has_contacts || packing.material.friction == 0.0;
  if (forces_known) {
    checks.push_back(below("force_imbalance", summary.force_imbalance, limits.force_imbalance, balance_advice));
    checks.push_back(below("torque_imbalance", summary.torque_imbalance, limits.torque_imbalance, balance_advice));
  } else {
    PhysicalCheck force = below("force_imbalance", coulomb_bound_imbalance(network, packing.n_grains(),
                                                                            packing.material.friction),
                                limits.force_imbalance, balance_advice);
    if (!force.passed)
      force.advice += " (the file stores no tangential forces: even forces at Coulomb's limit could not balance "
                      "the normal forces)";
    checks.push_back(force);
    checks.push_back({"torque_imbalance", true, false, kNaN, limits.torque_imbalance,
                      "not measured: the file stores no tangential forces, and with friction they carry the torques"});
  }
  PhysicalCheck stored{"stored_equilibrium", record.equilibrium != "not met", true, kNaN, kNaN, ""};
  if (!stored.passed)
    stored.advice = "the file marks this state as not equilibrated (run/equilibrium = \"not met\"): the run that "
                    "made it stopped before its criteria held; relax it further (granet relax)";
  checks.push_back(stored);
  return checks;
}

}  // namespace granet::network
