#pragma once
// Running the engine to static equilibrium, with progress reports and checkpoints.
#include <cstdint>
#include <functional>

#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {

struct RelaxationOptions {
  EquilibriumCriteria criteria;
  /// Limit on the engine's step count (counted from the start of the run, across resumes).
  std::int64_t max_steps = 10'000'000;
  /// Equilibrium is checked at engine steps that are multiples of this.
  std::int64_t check_interval = 200;
  /// The criteria must hold at this many consecutive checks.
  int consecutive_checks = 2;
  /// Set the time step from the contacts at every check (Engine::refresh_time_step), not only
  /// at rebuilds: for runs that press the contacts without rebuilding, a path's levels. Off in
  /// the preparation, whose stages rebuild as they creep (and whose pinned states it keeps).
  bool refresh_time_step = false;
};

/// What the relaxation loop carries besides the engine; a checkpoint stores it, so that a
/// resumed run stops at the same step as an uninterrupted one.
struct RelaxationProgress {
  int consecutive_met = 0;
};

struct RelaxationResult {
  bool converged = false;
  std::int64_t steps = 0;  ///< steps taken by this call
  double seconds = 0.0;
  EquilibriumReport report;
};

/// Called at every check with the engine and its current report.
using ProgressCallback = std::function<void(const Engine&, const EquilibriumReport&)>;

/// Writes into `state.run_*` the values `report` reached and which criteria they met, and
/// `equilibrium` = "met" if `converged`, else "not met" (docs/hdf5_schema.md).
void record_equilibrium(PackingState& state, const EquilibriumReport& report, bool converged);

/// Steps until the equilibrium criteria hold on `consecutive_checks` successive checks, or the
/// engine reaches `max_steps`. Deterministic: checks only read the state, at fixed step counts.
RelaxationResult relax(Engine& engine, const RelaxationOptions& options, const ProgressCallback& progress = {},
                       RelaxationProgress* progress_state = nullptr);

}  // namespace granet::dynamics
