#include "granet/dynamics/compression.hpp"

#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

#include "granet/core/error.hpp"

namespace granet::dynamics {

std::vector<double> levels_by_decades(double first, double last, int per_decade) {
  GRANET_REQUIRE(per_decade >= 1 && last > first, "decades: expected first < last and at least one level per decade");
  const int steps = static_cast<int>(std::lround((last - first) * per_decade));
  std::vector<double> levels;
  for (int k = 0; k <= steps; ++k) levels.push_back(std::pow(10.0, first + (last - first) * k / steps));
  return levels;
}

std::vector<double> seed_levels() {
  std::vector<double> levels;
  for (int k = 0; k <= 10; ++k) levels.push_back(1e4 * std::pow(3120.0, k / 10.0));
  return levels;
}

std::vector<PathState> oedometric_path(const Packing& start, const CompressionOptions& o, const LevelProgress& progress,
                                       const StateSink& sink) {
  GRANET_REQUIRE(!o.levels.empty(), "compress: no stress levels");
  for (double s : o.levels) GRANET_REQUIRE(std::isfinite(s) && s > 0.0, "compress: stress levels must be positive");
  std::vector<std::pair<double, bool>> path;
  for (double s : o.levels) path.emplace_back(s, true);
  if (o.unload)
    for (std::size_t k = o.levels.size() - 1; k-- > 0;) path.emplace_back(o.levels[k], false);

  const double mean_diameter = std::accumulate(start.diameter.begin(), start.diameter.end(), 0.0) / start.n_grains();
  EngineParameters parameters = o.parameters;
  auto rate_cap = [&](double sigma) { return o.inertia / (mean_diameter * std::sqrt(start.material.density / sigma)); };
  parameters.max_strain_rate = rate_cap(path.front().first);
  Engine engine(start, parameters, CellControl::oedometric(path.front().first));
  std::vector<PathState> states;
  RelaxationOptions relaxation;
  relaxation.criteria = o.criteria;
  for (const auto& [sigma1, loading] : path) {
    const auto begin = std::chrono::steady_clock::now();
    const std::int64_t first_step = engine.step_count();
    engine.set_control(CellControl::oedometric(sigma1));
    engine.set_max_strain_rate(rate_cap(sigma1));
    auto report = [&, s = sigma1](const Engine& e, const EquilibriumReport& r) {
      if (progress) progress(s, e, r);
    };
    relaxation.max_steps = engine.step_count() + o.max_steps_per_level;
    RelaxationResult r = relax(engine, relaxation, report);
    if (r.converged && o.stabilization_steps > 0) {
      engine.run(o.stabilization_steps);
      relaxation.max_steps = engine.step_count() + o.max_steps_per_level;
      r = relax(engine, relaxation, report);
    }
    PathState s;
    s.sigma1 = sigma1;
    s.loading = loading;
    s.converged = r.converged;
    s.steps = engine.step_count() - first_step;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    s.near_coulomb_fraction = engine.fraction_near_coulomb(0.01);
    s.state = engine.state();
    std::ostringstream label;
    label << (loading ? "loading" : "unloading") << " sigma1 = " << sigma1 << " Pa";
    s.state.label = label.str();
    s.state.run_numbers["sigma1"] = sigma1;
    s.state.run_numbers["loading"] = loading ? 1.0 : 0.0;
    s.state.run_numbers["near_coulomb_fraction"] = s.near_coulomb_fraction;
    s.state.run_numbers["level_steps"] = static_cast<double>(s.steps);
    s.state.run_numbers["stabilization_steps"] = static_cast<double>(o.stabilization_steps);
    record_equilibrium(s.state, r.report, r.converged);
    states.push_back(s);
    if (sink) sink(states.back());
  }
  return states;
}

}  // namespace granet::dynamics
