#include "study_series.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "compress_command.hpp"
#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/compression.hpp"
#include "granet/dynamics/preparation.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"

namespace granet::apps {
namespace {

std::string level_label(const PathPoint& p) {
  std::ostringstream label;
  label << (p.loading ? "loading" : "unloading") << " sigma1 = " << p.sigma1 << " Pa";
  return label.str();
}

/// The stored states must be those this description makes: same levels, same branches.
void check_stored(const std::vector<PackingState>& stored, const std::vector<PathPoint>& path, const StudySeries& s) {
  GRANET_REQUIRE(stored.size() <= path.size(), s.file + ": holds " + std::to_string(stored.size()) +
                                                   " states, the study's path has " + std::to_string(path.size()) +
                                                   ": made by another description (use another --out)");
  for (std::size_t k = 0; k < stored.size(); ++k) {
    const auto& numbers = stored[k].run_numbers;
    const auto sigma = numbers.find("sigma1"), loading = numbers.find("loading");
    const bool same = sigma != numbers.end() && loading != numbers.end() &&
                      std::abs(sigma->second - path[k].sigma1) <= 1e-9 * path[k].sigma1 &&
                      (loading->second != 0.0) == path[k].loading;
    GRANET_REQUIRE(same, s.file + ": state " + std::to_string(k) + " is not '" + level_label(path[k]) +
                             "': made by another description (use another --out)");
  }
}

void describe(PackingState& state) {
  const network::ContactNetwork net = network::build_contact_network(state.packing);
  describe_state(state, network::summarize(state.packing, net));
}

double seconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

}  // namespace

std::string StudySeries::name() const { return state + " s" + std::to_string(sample + 1); }

std::vector<StudySeries> study_series(const StudyDescription& d, const std::string& out) {
  std::vector<StudySeries> all;
  for (const std::string& state : d.states)
    for (std::size_t k = 0; k < d.samples; ++k)
      all.push_back({state, k, d.first_seed + k, (std::filesystem::path(out) / (state + "_s" + std::to_string(k + 1) + ".h5")).string()});
  return all;
}

std::size_t stored_states(const StudySeries& series) {
  return std::filesystem::exists(series.file) ? count_granet_hdf5_states(series.file) : 0;
}

void run_series_dem(const StudyDescription& d, const StudySeries& s, std::mutex& hdf5, const SeriesProgress& progress) {
  const std::vector<PathPoint> path = study_path(d);
  std::vector<PackingState> series;
  {
    std::lock_guard<std::mutex> lock(hdf5);
    if (std::filesystem::exists(s.file)) series = read_granet_hdf5(s.file);
  }
  check_stored(series, path, s);
  auto store = [&](PackingState state, double seconds) {
    describe(state);
    series.push_back(std::move(state));
    {
      std::lock_guard<std::mutex> lock(hdf5);
      write_granet_hdf5(s.file, series);
    }
    if (progress.stored) progress.stored(series.size() - 1, seconds);
  };
  if (series.empty()) {
    const auto begin = std::chrono::steady_clock::now();
    dynamics::PreparationOptions o;
    o.state = s.state;
    o.n = d.n;
    o.seed = s.seed;
    o.sigma1 = path.front().sigma1;
    o.inertia = d.preparation_inertia;
    o.fixed_shear = d.fixed_shear;
    o.axial_dilation = d.axial_dilation;
    o.minimise = !d.damped_dynamics;
    o.parameters.time_step_fraction = d.time_step_fraction;
    const dynamics::PreparationResult made =
        dynamics::prepare(o, [&](const std::string& stage, const dynamics::Engine& e, const dynamics::EquilibriumReport& r) {
          if (!progress.running) return;
          char text[160];
          std::snprintf(text, sizeof text, "%s preparing (%s, step %lld, phi %.4f, imbalance %.1e)", s.name().c_str(),
                        stage.c_str(), static_cast<long long>(e.step_count()), e.solid_fraction(), r.force_imbalance);
          progress.running(text);
        });
    PackingState state = made.state;
    state.label = level_label(path.front());
    state.run_numbers["sigma1"] = path.front().sigma1;
    state.run_numbers["loading"] = 1.0;
    store(std::move(state), seconds_since(begin));
  }
  for (std::size_t k = series.size(); k < path.size(); ++k) {
    const auto begin = std::chrono::steady_clock::now();
    PackingState start;
    {
      // The level starts from the state as stored, so that a rerun after a kill starts it
      // from the same numbers.
      std::lock_guard<std::mutex> lock(hdf5);
      start = read_granet_hdf5_state(s.file, static_cast<long>(k - 1));
    }
    dynamics::CompressionOptions o;
    o.levels = {path[k].sigma1};
    o.inertia = d.path_inertia;
    o.fixed_shear = d.fixed_shear;
    o.stabilization_steps = d.stabilization_steps;
    o.parameters.time_step_fraction = d.time_step_fraction;
    const std::vector<dynamics::PathState> level = dynamics::oedometric_path(
        start.packing, o, [&](double sigma1, const dynamics::Engine& e, const dynamics::EquilibriumReport& r) {
          if (!progress.running) return;
          char text[160];
          std::snprintf(text, sizeof text, "%s level %zu/%zu (%s %.3g Pa, step %lld, imbalance %.1e)", s.name().c_str(),
                        k + 1, path.size(), path[k].loading ? "loading" : "unloading", sigma1,
                        static_cast<long long>(e.step_count()), r.force_imbalance);
          progress.running(text);
        });
    PackingState state = level.front().state;
    // One level per call: the branch and the strain since the path's start are the study's.
    state.label = level_label(path[k]);
    state.run_numbers["loading"] = path[k].loading ? 1.0 : 0.0;
    state.strain += start.strain;
    store(std::move(state), seconds_since(begin));
  }
}

}  // namespace granet::apps
