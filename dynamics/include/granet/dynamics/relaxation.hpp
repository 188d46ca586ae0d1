#pragma once
// Running the engine to static equilibrium, with progress reports and checkpoints.
#include <cstdint>
#include <functional>

#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {

struct RelaxationOptions {
  EquilibriumCriteria criteria;
  std::int64_t max_steps = 10'000'000;
  /// Steps between equilibrium checks (and progress reports).
  std::int64_t check_interval = 200;
  /// The criteria must hold at this many consecutive checks (1: the first time they hold).
  int consecutive_checks = 2;
};

struct RelaxationResult {
  bool converged = false;
  std::int64_t steps = 0;  ///< steps taken by this call
  double seconds = 0.0;
  EquilibriumReport report;
};

/// Called at every check with the engine and its current report.
using ProgressCallback = std::function<void(const Engine&, const EquilibriumReport&)>;

/// Steps until the equilibrium criteria hold (on `consecutive_checks` successive checks) or
/// `max_steps` is reached. Deterministic: checks only read the state.
RelaxationResult relax(Engine& engine, const RelaxationOptions& options, const ProgressCallback& progress = {});

}  // namespace granet::dynamics
