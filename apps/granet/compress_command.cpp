#include "compress_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "checkpoint_options.hpp"
#include "exit_status.hpp"
#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/compression.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"
#include "command_forms.hpp"
#include "json_output.hpp"
#include "packing_options.hpp"
#include "progress_line.hpp"
#include "writable_outputs.hpp"

namespace granet::apps {

void describe_state(PackingState& state, const network::StateSummary& s) {
  state.run_numbers["phi"] = s.solid_fraction;
  state.run_numbers["z"] = s.coordination;
  state.run_numbers["z_star"] = s.backbone_coordination;
  state.run_numbers["x0"] = s.rattler_fraction;
  state.run_numbers["K0"] = s.k0;
  state.run_numbers["c2"] = s.c2;
  state.run_numbers["f2"] = s.f2;
  for (int a = 0; a < 3; ++a) state.run_numbers["sigma_measured_" + std::to_string(a + 1)] = s.stress(a, a);
}

namespace {

struct CompressCommandOptions {
  PackingOptions packing;
  dynamics::CompressionOptions path;
  std::vector<double> sigma1;
  std::string decades;
  std::string out;
  CheckpointOptions checkpoints;
  bool json = false;
  bool quiet = false;
};

std::vector<double> parse_decades(const std::string& text) {
  double first = 0.0, last = 0.0;
  int per_decade = 0;
  char colon1 = 0, colon2 = 0;
  std::istringstream in(text);
  in >> first >> colon1 >> last >> colon2 >> per_decade;
  GRANET_REQUIRE(in && colon1 == ':' && colon2 == ':' && in.peek() == EOF,
                 "option --decades: expected a:b:n (log10 of the first and last sigma1 in Pa, levels per decade), got '" +
                     text + "'");
  return dynamics::levels_by_decades(first, last, per_decade);
}

/// One row of the path's table and JSON: the starting state or a level.
struct PathRow {
  std::string branch;  ///< start, loading or unloading
  double sigma1;       ///< the level's imposed sigma11; NaN: the state's measured one (the start) [Pa]
  Eigen::Matrix3d strain;
  double slip;         ///< fraction of contacts near Coulomb's limit; NaN for the start
  std::int64_t steps;
  double seconds;
  bool converged;
  std::string equilibrium;  ///< as printed: met, NOT met, or the start's record
};

nlohmann::json row_json(std::size_t index, const PathRow& r, const network::StateSummary& s) {
  return {{"index", index},
          {"branch", r.branch},
          {"loading", r.branch == "start" ? nlohmann::json(nullptr) : nlohmann::json(r.branch == "loading")},
          {"sigma1", r.sigma1},
          {"eps11", r.strain(0, 0)},
          {"eps22", r.strain(1, 1)},
          {"eps33", r.strain(2, 2)},
          {"phi", s.solid_fraction},
          {"z", s.coordination},
          {"z_star", s.backbone_coordination},
          {"x0", s.rattler_fraction},
          {"K0", s.k0},
          {"c2", s.c2},
          {"f2", s.f2},
          {"near_coulomb_fraction", to_json(r.slip)},
          {"steps", r.steps},
          {"seconds", r.seconds},
          {"converged", r.converged}};
}

void print_row(const PathRow& r, const network::StateSummary& s) {
  char slip[16] = "-";
  if (std::isfinite(r.slip)) std::snprintf(slip, sizeof slip, "%.3f", r.slip);
  std::printf("%-9s %-12.5g %9.2e %7.4f %6.3f %6.3f %6.3f %6.3f %7.4f %7.4f %6s %8.1f %s\n", r.branch.c_str(), r.sigma1,
              r.strain(0, 0), s.solid_fraction, s.coordination, s.backbone_coordination, s.rattler_fraction, s.k0,
              s.c2, s.f2, slip, r.seconds, r.equilibrium.c_str());
}

/// The report's JSON on rank 0 (null elsewhere); printed (as JSON or a table, row by row) if `print`.
nlohmann::json run_compress(CompressCommandOptions& o, bool root, const ReadResult* in_memory, bool print) {
  if (!root) return nullptr;  // the DEM is serial
  o.checkpoints.default_path(o.out);
  require_writable_outputs({{"--out", o.out}, {"--checkpoint", o.checkpoints.schedule.path}});
  GRANET_REQUIRE(o.sigma1.empty() || o.decades.empty(), "compress: give --sigma1 or --decades, not both");
  o.path.levels = !o.sigma1.empty() ? o.sigma1 : !o.decades.empty() ? parse_decades(o.decades) : dynamics::seed_levels();
  const ReadResult read = o.packing.read(in_memory);
  if (print)
    for (const std::string& note : read.notes) std::cerr << "note: " << o.packing.path << ": " << note << '\n';
  ProgressLine progress(!o.quiet);
  std::vector<PackingState> series;
  nlohmann::json rows = nlohmann::json::array();
  bool all_converged = true;
  const bool table = print && !o.json;
  if (table) std::printf("%-9s %-12s %9s %7s %6s %6s %6s %6s %7s %7s %6s %8s %s\n", "branch", "sigma1 Pa", "eps11",
                           "phi", "z", "z*", "x0", "K0", "c2", "f2", "slip", "seconds", "equilibrium");
  // Every stored state: its summary into its run/ record, the series rewritten (atomically, so
  // a killed path keeps its states; `write` false defers that to a later state), and a row of
  // the table and the JSON.
  auto store = [&](PackingState state, PathRow row, bool write = true) {
    const network::ContactNetwork net = network::build_contact_network(state.packing);
    const network::StateSummary summary = network::summarize(state.packing, net);
    if (!std::isfinite(row.sigma1)) row.sigma1 = summary.stress(0, 0);  // the start: as measured
    describe_state(state, summary);
    series.push_back(std::move(state));
    if (write) write_granet_hdf5(o.out, series);
    rows.push_back(row_json(series.size() - 1, row, summary));
    if (table) print_row(row, summary);
    std::fflush(stdout);
  };
  if (o.checkpoints.resume) {
    // The states stored before the checkpoint's level are in OUT already (a state stored after
    // the checkpoint was written is stored again, identically, by the resumed run).
    const std::size_t level = dynamics::resumed_path_level(o.checkpoints.schedule.path);
    GRANET_REQUIRE(std::filesystem::exists(o.out), o.out + ": the series to resume is missing");
    std::vector<PackingState> stored = read_granet_hdf5(o.out);
    GRANET_REQUIRE(stored.size() >= level + 1, o.out + ": holds " + std::to_string(stored.size()) +
                                                    " states, fewer than the checkpoint's " +
                                                    std::to_string(level + 1) + " (start and finished levels)");
    stored.resize(level + 1);
    for (std::size_t k = 0; k < stored.size(); ++k) {
      const PackingState& state = stored[k];
      auto number = [&](const char* name) {
        const auto found = state.run_numbers.find(name);
        return found == state.run_numbers.end() ? std::numeric_limits<double>::quiet_NaN() : found->second;
      };
      const auto equilibrium = state.run_texts.find("equilibrium");
      const std::string met = equilibrium == state.run_texts.end() ? "unknown" : equilibrium->second;
      const bool loading = number("loading") != 0.0;
      const bool start = k == 0;
      const double unknown = std::numeric_limits<double>::quiet_NaN();
      const PathRow row{start ? "start" : loading ? "loading" : "unloading",
                        start ? unknown : number("sigma1"),
                        state.strain,
                        start ? unknown : number("near_coulomb_fraction"),
                        start ? 0 : static_cast<std::int64_t>(number("level_steps")),
                        0.0,
                        met != "not met",
                        start ? met : met == "met" ? "met" : "NOT met"};
      store(state, row, /*write=*/k + 1 == stored.size());  // the series once, not once per state
    }
  } else {
    // The series starts with the state the path starts from (its record kept), so that its
    // tables and the moduli along the path include the starting point.
    PackingState start;
    start.packing = read.packing;
    start.label = "start";
    start.run_numbers = read.run_numbers;
    if (!read.equilibrium.empty()) start.run_texts["equilibrium"] = read.equilibrium;
    start.run_texts["source"] = o.packing.path;
    const double measured = std::numeric_limits<double>::quiet_NaN();
    store(start, {"start", measured, Eigen::Matrix3d::Zero(), measured, 0, 0.0,
                  read.equilibrium != "not met", read.equilibrium.empty() ? "unknown" : read.equilibrium});
  }
  dynamics::oedometric_path(
      read.packing, o.path,
      [&](double sigma1, const dynamics::Engine& e, const dynamics::EquilibriumReport& r) {
        char text[200];
        std::snprintf(text, sizeof text, "sigma1 %.4g Pa: step %lld  phi %.5f  sigma11 %.5g Pa  force imbalance %.2e  %.0f s",
                      sigma1, static_cast<long long>(e.step_count()), e.solid_fraction(), e.stress()(0, 0),
                      r.force_imbalance, progress.elapsed());
        progress.update(text);
      },
      [&](const dynamics::PathState& s) {
        progress.finish();
        all_converged = all_converged && s.converged;
        store(s.state, {s.loading ? "loading" : "unloading", s.sigma1, s.state.strain, s.near_coulomb_fraction,
                        s.steps, s.seconds, s.converged, s.converged ? "met" : "NOT met"});
      },
      o.checkpoints.protocol());
  const nlohmann::json out = {{"out", o.out}, {"converged", all_converged}, {"states", rows}};
  if (print && o.json) std::cout << out.dump(2) << std::endl;
  if (!all_converged) command_exit_status() = exit_not_converged;
  return out;
}

void declare_compress_options(CLI::App& command, CompressCommandOptions& o) {
  o.packing.declare(command);
  command.add_option("--sigma1", o.sigma1, "Comma-separated sigma1 levels of the loading branch [Pa]")->delimiter(',');
  command.add_option("--decades", o.decades, "a:b:n = levels from 10^a to 10^b Pa, n per decade");
  command.add_flag("--unload", o.path.unload, "Then unload through the same levels");
  command.add_flag("--fixed-shear", o.path.fixed_shear,
                   "Hold the shear strains (the cell does not tilt) instead of imposing zero shear stress");
  command.add_option("--out", o.out, "Output granet HDF5 series")->required();
  command.add_option("--inertia", o.path.inertia, "Inertia number capping the strain rate")->capture_default_str();
  command.add_option("--stabilization", o.path.stabilization_steps, "Steps at fixed stress before storing a state")
      ->capture_default_str();
  command.add_option("--force-tol", o.path.criteria.force, "Equilibrium: max |net force| / <F_N>")->capture_default_str();
  // --global-damping: the former name, kept as an alias.
  command.add_option("--local-damping,--global-damping", o.path.parameters.local_damping,
                     "Cundall's local damping fraction")
      ->capture_default_str();
  command.add_option("--damping", o.path.parameters.normal_damping, "Normal viscous damping, fraction of critical")
      ->capture_default_str();
  command.add_option("--tangential-damping", o.path.parameters.tangential_damping,
                     "Tangential viscous damping, fraction of critical")
      ->capture_default_str();
  command.add_flag("--no-unloading-rescale{false}", o.path.parameters.tangential_unloading_rescale,
                   "Keep the tangential force when a contact unloads instead of scaling it by K_T,new/K_T,old");
  command.add_option("--dt-fraction", o.path.parameters.time_step_fraction, "Time step as a fraction of min sqrt(m*/K_N)")
      ->capture_default_str();
  command.add_option("--cell-mass", o.path.parameters.cell_mass_factor, "Cell inertia, in units of the total grain mass")
      ->capture_default_str();
  command.add_option("--cell-damping", o.path.parameters.cell_damping, "Cell damping, fraction of critical")
      ->capture_default_str();
  command.add_option("--threads", o.path.parameters.threads, "Threads of the force loop; 0 = 1 (a second thread pays only on dense fixed-cell or minimised runs, docs/benchmarks.md; bitwise reproducible for a given count)")
      ->capture_default_str();
  command.add_option("--max-steps", o.path.max_steps_per_level, "Give up a level after this many steps")
      ->capture_default_str();
  o.checkpoints.declare(command);
  command.add_flag("--json", o.json, "Print one JSON object with a row per state");
  command.add_flag("--quiet", o.quiet, "No progress on stderr");
}

}  // namespace

void register_compress_command(CLI::App& app, const MpiSession& mpi) {
  register_command(app, mpi, "compress", "Oedometric loading path: one equilibrated state per sigma1 level",
                   declare_compress_options, run_compress);
}

nlohmann::json compress_json(const std::vector<std::string>& args, const ReadResult* in_memory) {
  return command_json("compress", args, in_memory, declare_compress_options, run_compress);
}

}  // namespace granet::apps
