#include "granet/dynamics/relaxation.hpp"

#include <algorithm>
#include <chrono>

namespace granet::dynamics {

RelaxationResult relax(Engine& engine, const RelaxationOptions& options, const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  RelaxationResult result;
  int held = 0;
  while (true) {
    result.report = engine.equilibrium(options.criteria);
    if (progress) progress(engine, result.report);
    held = result.report.met() ? held + 1 : 0;
    if (held >= std::max(1, options.consecutive_checks)) {
      result.converged = true;
      break;
    }
    if (result.steps >= options.max_steps) break;
    const std::int64_t chunk = std::min(options.check_interval, options.max_steps - result.steps);
    engine.run(chunk);
    result.steps += chunk;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace granet::dynamics
