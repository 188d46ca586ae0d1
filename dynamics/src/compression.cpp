#include "granet/dynamics/compression.hpp"

#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>

#include "granet/core/error.hpp"
#include "granet/dynamics/run_record.hpp"

namespace granet::dynamics {
namespace {

/// Where the path's loop is, stored in each checkpoint: the level, and within it the phase —
/// reaching the level, the stabilization steps (until `phase_end`), equilibrium again.
struct PathCursor {
  enum Phase { reach = 0, stabilize = 1, settle = 2 };
  std::size_t level = 0;
  int phase = reach;
  std::int64_t level_first_step = 0;
  std::int64_t phase_end = 0;
  RelaxationProgress relax;
};

void write_cursor(const PathCursor& c, PackingState& s) {
  s.run_numbers["path_cursor_level"] = static_cast<double>(c.level);
  s.run_numbers["path_cursor_phase"] = c.phase;
  s.run_numbers["path_cursor_level_first_step"] = static_cast<double>(c.level_first_step);
  s.run_numbers["path_cursor_phase_end"] = static_cast<double>(c.phase_end);
  write_record(c.relax, s);
}

PathCursor read_cursor(const PackingState& s, const std::string& where) {
  const auto number = [&](const char* name) { return checkpoint_number(s, name, where, "compress"); };
  PathCursor c;
  c.level = static_cast<std::size_t>(number("path_cursor_level"));
  c.phase = static_cast<int>(number("path_cursor_phase"));
  c.level_first_step = static_cast<std::int64_t>(number("path_cursor_level_first_step"));
  c.phase_end = static_cast<std::int64_t>(number("path_cursor_phase_end"));
  c.relax = read_record<RelaxationProgress>(s, where);
  GRANET_REQUIRE(c.phase >= PathCursor::reach && c.phase <= PathCursor::settle, where + ": run/path_cursor_phase: unknown");
  return c;
}

/// What a resumed path must share with the one that wrote the checkpoint.
OptionNumbers path_options(const CompressionOptions& o) {
  OptionNumbers n;
  n["path_levels"] = static_cast<double>(o.levels.size());
  for (std::size_t k = 0; k < o.levels.size(); ++k) n["path_level_" + std::to_string(k)] = o.levels[k];
  n["path_unload"] = o.unload;
  n["path_inertia"] = o.inertia;
  n["path_stabilization_steps"] = static_cast<double>(o.stabilization_steps);
  n["path_fixed_shear"] = o.fixed_shear;
  n["path_max_steps_per_level"] = static_cast<double>(o.max_steps_per_level);
  add_engine_options("path_", o.criteria, o.parameters, n);
  return n;
}

}  // namespace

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

std::size_t resumed_path_level(const std::string& checkpoint_path) {
  return read_cursor(read_checkpoint(checkpoint_path), checkpoint_path).level;
}

std::vector<PathState> oedometric_path(const Packing& start, const CompressionOptions& o, const LevelProgress& progress,
                                       const StateSink& sink, const ProtocolCheckpoints& checkpoints) {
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
  auto control = [&](double sigma1) {
    const CellControl c = CellControl::oedometric(sigma1);
    return o.fixed_shear ? c.with_fixed_shear() : c;
  };
  const OptionNumbers options = path_options(o);
  PathCursor cursor;
  std::optional<Engine> resumed;
  if (checkpoints.resume) {
    const std::string& where = checkpoints.schedule.path;
    const PackingState checkpoint = read_checkpoint(where);
    require_same_options(checkpoint, options, where);
    cursor = read_cursor(checkpoint, where);
    GRANET_REQUIRE(cursor.level < path.size(), where + ": run/path_cursor_level: beyond the path");
    resumed.emplace(Engine::resume(checkpoint, where));
  }
  Engine engine = resumed ? std::move(*resumed) : Engine(start, parameters, control(path.front().first));
  Checkpointer checkpointer(checkpoints.schedule, [&](PackingState& s) {
    write_options(options, s);
    write_cursor(cursor, s);
  });
  checkpointer.attach(engine);

  std::vector<PathState> states;
  RelaxationOptions relaxation;
  relaxation.criteria = o.criteria;
  relaxation.refresh_time_step = true;  // the levels press the contacts without rebuilds
  bool resuming = checkpoints.resume;
  for (std::size_t level = cursor.level; level < path.size(); ++level) {
    const auto [sigma1, loading] = path[level];
    const auto begin = std::chrono::steady_clock::now();
    if (!resuming) {
      cursor = PathCursor{level, PathCursor::reach, engine.step_count(), 0, {}};
      engine.set_control(control(sigma1));
      engine.set_max_strain_rate(rate_cap(sigma1));
      // The contacts stiffened over the levels before (no rebuild need happen: the strains are
      // small), so the step set at the last rebuild is too long for them: at 0.2 of sqrt(m*/K_N)
      // a 1000-grain DHi's level at 1.25 MPa ran unstable for 20 000 steps and ended at K0 0.72
      // between 0.50 and 0.51 (docs/dynamics.md). The relaxation refreshes it at every check
      // too, as the level presses them further.
      engine.refresh_time_step();
    }
    resuming = false;
    auto report = [&, s = sigma1](const Engine& e, const EquilibriumReport& r) {
      if (progress) progress(s, e, r);
    };
    RelaxationResult r;
    if (cursor.phase == PathCursor::reach) {
      relaxation.max_steps = cursor.level_first_step + o.max_steps_per_level;
      r = relax(engine, relaxation, report, &cursor.relax);
      if (r.converged && o.stabilization_steps > 0) {
        cursor.phase = PathCursor::stabilize;
        cursor.phase_end = engine.step_count() + o.stabilization_steps;
        cursor.relax = {};
      }
    }
    if (cursor.phase == PathCursor::stabilize) {
      engine.run(cursor.phase_end - engine.step_count());
      cursor.phase = PathCursor::settle;
    }
    if (cursor.phase == PathCursor::settle) {
      relaxation.max_steps = cursor.phase_end + o.max_steps_per_level;
      r = relax(engine, relaxation, report, &cursor.relax);
    }
    PathState s;
    s.sigma1 = sigma1;
    s.loading = loading;
    s.converged = r.converged;
    s.steps = engine.step_count() - cursor.level_first_step;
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
    s.state.run_numbers["fixed_shear"] = o.fixed_shear ? 1.0 : 0.0;
    record_equilibrium(s.state, r.report, r.converged);
    states.push_back(s);
    if (sink) sink(states.back());
  }
  return states;
}

}  // namespace granet::dynamics
