#include "granet/network/physical_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granet::network {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Passed when `value` is finite and at most `limit`.
PhysicalCheck bounded(const char* name, double value, double limit, const std::string& advice) {
  PhysicalCheck check{name, std::isfinite(value) && value <= limit, value, limit, ""};
  if (!check.passed) check.advice = advice;
  return check;
}

}  // namespace

std::vector<PhysicalCheck> check_physics(const ContactNetwork& network, const StateSummary& summary,
                                         const std::string& stored_equilibrium, const CheckLimits& limits) {
  std::vector<PhysicalCheck> checks;
  // Diameters twice too large (a radius column holding diameters) multiply Phi by 8.
  const bool doubled = summary.solid_fraction / 8.0 > 0.3 && summary.solid_fraction / 8.0 <= limits.solid_fraction;
  checks.push_back(bounded("solid_fraction", summary.solid_fraction, limits.solid_fraction,
                           doubled ? "no sphere packing is denser than 0.7405; Phi / 8 would be plausible: are the "
                                     "diameters twice too large (a radius column holding diameters)?"
                                   : "no sphere packing is denser than 0.7405: check the diameters and the cell"));
  double largest = 0.0;
  for (const Contact& c : network.contacts) largest = std::max(largest, c.overlap);
  const std::string overlap_advice =
      "Hertz's law is meant for overlaps of a few percent of the diameter at most: relax the packing under a "
      "lower stress, or check the diameters (radius and diameter swapped?)";
  checks.push_back(bounded("max_overlap", network.contacts.empty() ? 0.0 : largest / summary.mean_diameter,
                           limits.max_overlap, overlap_advice));
  checks.push_back(bounded("mean_overlap", network.backbone.empty() ? 0.0 : summary.mean_overlap, limits.mean_overlap,
                           overlap_advice));
  const std::string balance_advice =
      "the packing is not in static equilibrium, and the stiffness-matrix moduli describe an equilibrated state: "
      "relax it first (granet relax)";
  checks.push_back(bounded("force_imbalance", summary.force_imbalance, limits.force_imbalance,
                           network.backbone.empty() ? "no force-carrying contacts" : balance_advice));
  checks.push_back(bounded("torque_imbalance", summary.torque_imbalance, limits.torque_imbalance,
                           network.backbone.empty() ? "no force-carrying contacts" : balance_advice));
  PhysicalCheck record{"stored_equilibrium", stored_equilibrium != "not met", kNaN, kNaN, ""};
  if (!record.passed)
    record.advice = "the file marks this state as not equilibrated (run/equilibrium = \"not met\"): the run that "
                    "made it stopped before its criteria held; relax it further (granet relax)";
  checks.push_back(record);
  return checks;
}

}  // namespace granet::network
