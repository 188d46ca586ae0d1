#pragma once
// Checks that a packing is one the stiffness-matrix moduli mean something for: a physically
// plausible solid fraction, small overlaps (Hertz's law), static equilibrium by the measures
// of docs/equilibrium.md, and the state's own equilibrium record. A failed check is a warning
// with what it means and what to do; the commands turn warnings into errors with --strict.
#include <string>
#include <vector>

#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"

namespace granet::network {

struct CheckLimits {
  double solid_fraction = 0.7405;  ///< the densest sphere packing, pi / sqrt(18)
  double max_overlap = 0.05;       ///< largest h / <D>: Hertz is meant for a few percent at most
  double mean_overlap = 0.01;      ///< <h> / <D> over the backbone
  double force_imbalance = 1e-4;   ///< the DEM's default criteria
  double torque_imbalance = 1e-4;
};

struct PhysicalCheck {
  std::string name;    ///< solid_fraction, max_overlap, mean_overlap, force_imbalance, torque_imbalance, stored_equilibrium
  bool passed = true;
  double value = 0.0;  ///< NaN where the check has no number (stored_equilibrium)
  double limit = 0.0;
  std::string advice;  ///< what a failure means and what to do; empty when passed
};

/// The checks in a fixed order. `stored_equilibrium` is the state's run/equilibrium record
/// ("met", "not met", or empty when the file has none).
std::vector<PhysicalCheck> check_physics(const ContactNetwork& network, const StateSummary& summary,
                                         const std::string& stored_equilibrium, const CheckLimits& limits = {});

}  // namespace granet::network
