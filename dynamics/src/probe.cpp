#include "granet/dynamics/probe.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace granet::dynamics {
namespace {

/// Strain tensor of unit Voigt direction `k` (11, 22, 33, 23, 31, 12; engineering shear).
Eigen::Matrix3d voigt_strain(int k, double amplitude) {
  static const int rows[6] = {0, 1, 2, 1, 2, 0}, cols[6] = {0, 1, 2, 2, 0, 1};
  Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
  if (k < 3) {
    e(k, k) = amplitude;
  } else {
    e(rows[k], cols[k]) = e(cols[k], rows[k]) = 0.5 * amplitude;
  }
  return e;
}

Eigen::Matrix<double, 6, 1> voigt_stress(const Eigen::Matrix3d& s) {
  Eigen::Matrix<double, 6, 1> v;
  v << s(0, 0), s(1, 1), s(2, 2), 0.5 * (s(1, 2) + s(2, 1)), 0.5 * (s(2, 0) + s(0, 2)), 0.5 * (s(0, 1) + s(1, 0));
  return v;
}

}  // namespace

ProbeOptions::ProbeOptions() {
  parameters.local_damping = 0.3;  // speeds up the relaxations; no effect on the equilibria
  relaxation.criteria.force = 1e-8;
  relaxation.criteria.torque = 1e-8;
  relaxation.criteria.kinetic = 1e-12;
  relaxation.max_steps = 2'000'000;
  relaxation.check_interval = 100;
}

ProbeResult probe_moduli(const Packing& packing, const ProbeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ProbeResult result;
  const Packing& base = packing;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> response[2];
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      Engine engine(base, options.parameters, CellControl::fixed());
      if (!options.sliding) engine.set_friction(std::numeric_limits<double>::infinity());
      engine.stop_motion();
      engine.apply_strain(voigt_strain(k, sign * options.amplitude));
      const RelaxationResult relaxed = relax(engine, options.relaxation);
      result.converged = result.converged && relaxed.converged;
      result.steps += relaxed.steps;
      result.sliding_contacts = std::max(result.sliding_contacts, engine.n_sliding());
      response[side] = voigt_stress(engine.stress());  // eq. (5); its kinetic part is nil at rest
    }
    result.moduli.col(k) = (response[0] - response[1]) / (2.0 * options.amplitude);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace granet::dynamics
