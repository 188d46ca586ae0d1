#include "granet/dynamics/relaxation.hpp"

#include <algorithm>
#include <chrono>

#include "granet/dynamics/run_record.hpp"

namespace granet::dynamics {

void record_equilibrium(PackingState& s, const EquilibriumReport& e, bool converged) {
  write_record(e, s);
  s.run_texts["equilibrium"] = converged ? "met" : "not met";
}

RelaxationResult relax(Engine& engine, const RelaxationOptions& options, const ProgressCallback& progress,
                       RelaxationProgress* progress_state) {
  const auto start = std::chrono::steady_clock::now();
  RelaxationProgress local;
  RelaxationProgress& state = progress_state ? *progress_state : local;
  const std::int64_t interval = std::max<std::int64_t>(1, options.check_interval);
  const std::int64_t first = engine.step_count();
  RelaxationResult result;
  while (true) {
    if (engine.step_count() % interval == 0 || engine.step_count() >= options.max_steps) {
      result.report = engine.equilibrium(options.criteria);
      if (progress) progress(engine, result.report);
      state.consecutive_met = result.report.met() ? state.consecutive_met + 1 : 0;
      if (state.consecutive_met >= std::max(1, options.consecutive_checks)) {
        result.converged = true;
        break;
      }
      if (engine.step_count() >= options.max_steps) break;
    }
    // Up to the next check. The refresh falls at check steps, which a resumed run reaches as
    // the uninterrupted one does: the same steps, bit for bit.
    if (options.refresh_time_step && engine.step_count() % interval == 0) engine.refresh_time_step();
    const std::int64_t next = std::min(options.max_steps, (engine.step_count() / interval + 1) * interval);
    engine.run(next - engine.step_count());
  }
  result.steps = engine.step_count() - first;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace granet::dynamics
