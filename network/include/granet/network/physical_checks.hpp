#pragma once
// Checks that a packing is one the stiffness-matrix moduli mean something for: a physically
// plausible solid fraction, small overlaps (Hertz's law), static equilibrium by the measures
// of docs/equilibrium.md, and the state's own equilibrium record. A failed check is a warning
// with what it means and what to do; the commands turn warnings into errors with --strict.
#include <limits>
#include <string>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"

namespace granet::network {

struct CheckLimits {
  /// The densest sphere packing, pi / sqrt(18); the check allows 0.7405 / (1 - <h>/<D>)^3 for
  /// spheres overlapping by <h> on average.
  double solid_fraction = 0.7405;
  double max_overlap = 0.05;       ///< largest h / <D>: Hertz is meant for a few percent at most
  double mean_overlap = 0.01;      ///< <h> / <D> over the backbone
  double force_imbalance = 1e-4;   ///< the DEM's default criteria, unless the state has its own
  double torque_imbalance = 1e-4;
};

/// What the file says about the state besides its grains.
struct StateRecord {
  std::string equilibrium;  ///< run/equilibrium: "met", "not met", or empty when the file has none
  /// The equilibrium criteria the state was relaxed with (run/criterion_force, _torque); NaN:
  /// none recorded, the defaults of CheckLimits apply.
  double force_criterion = std::numeric_limits<double>::quiet_NaN();
  double torque_criterion = std::numeric_limits<double>::quiet_NaN();
};

struct PhysicalCheck {
  std::string name;    ///< solid_fraction, max_overlap, mean_overlap, force_imbalance, torque_imbalance, stored_equilibrium
  bool passed = true;
  bool measured = true;  ///< false: the file lacks what the check needs (see `advice`)
  double value = 0.0;    ///< NaN where the check has no number (stored_equilibrium)
  double limit = 0.0;
  std::string advice;  ///< what a failure means and what to do, or why it was not measured
};

/// The checks in a fixed order. A frictional packing whose file stores no contacts (so no
/// tangential forces) cannot have its balance measured: its force check is then the bound
/// max over grains of (|sum F_N n| - mu sum F_N) / <F_N>, which tangential forces within
/// Coulomb's limit cannot bring to zero, and its torque check is not measured.
std::vector<PhysicalCheck> check_physics(const Packing& packing, const ContactNetwork& network,
                                         const StateSummary& summary, const StateRecord& record,
                                         CheckLimits limits = {});

}  // namespace granet::network
