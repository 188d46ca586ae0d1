#pragma once
// The dynamic cross-check of the stiffness-matrix moduli: strain an equilibrated state by
// +-epsilon in each of the six Voigt directions, relax it in the fixed cell, and take the
// stress increments (central differences).
#include <cstddef>

#include <Eigen/Core>

#include "granet/core/matrix6.hpp"
#include "granet/core/packing.hpp"
#include "granet/dynamics/relaxation.hpp"

namespace granet::dynamics {

struct ProbeOptions {
  double amplitude = 1e-6;  ///< epsilon (engineering strain for the shear directions)
  bool sliding = false;     ///< false: contacts cannot slide (mu = infinity) during the probe
  EngineParameters parameters;
  /// Relaxation of each strained state. The force threshold is relative to <F_N>, and must be
  /// far below the force increments of the probe (about epsilon / (h/d) <F_N>).
  RelaxationOptions relaxation;
  ProbeOptions();
};

struct ProbeResult {
  Matrix6 moduli = Matrix6::Zero();  ///< C [Pa], Voigt
  std::size_t sliding_contacts = 0;  ///< largest number sliding at the end of one probe
  bool converged = true;             ///< every relaxation met its criteria
  std::int64_t steps = 0;
  double seconds = 0.0;
};

/// Runs the twelve probes from `packing` (which should be in equilibrium). Serial.
ProbeResult probe_moduli(const Packing& packing, const ProbeOptions& options = {});

}  // namespace granet::dynamics
