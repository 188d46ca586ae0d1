#include "relax_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>

#include "checkpoint_options.hpp"
#include "engine_options.hpp"
#include "exit_status.hpp"
#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/checkpoint.hpp"
#include "granet/dynamics/relaxation.hpp"
#include "granet/dynamics/run_record.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"
#include "command_forms.hpp"
#include "json_output.hpp"
#include "packing_options.hpp"
#include "progress_line.hpp"
#include "writable_outputs.hpp"

namespace granet::apps {
namespace {

struct RelaxCommandOptions {
  PackingOptions packing;
  EngineOptions engine;
  ImposedState imposed;
  std::string out;
  CheckpointOptions checkpoints;
  bool json = false;
  bool quiet = false;
};

std::string progress_text(const dynamics::Engine& e, const dynamics::EquilibriumReport& r, double seconds,
                          double tolerance, double first_imbalance, double first_seconds) {
  char text[320];
  const Eigen::Matrix3d& s = e.stress();
  const double z = e.n_grains() ? 2.0 * static_cast<double>(r.contacts) / static_cast<double>(e.n_grains()) : 0.0;
  // Time left: from the decay rate of the force imbalance so far (log-linear), if it decays.
  std::string left = "?";
  if (std::isfinite(r.force_imbalance) && std::isfinite(first_imbalance) && r.force_imbalance < first_imbalance &&
      seconds > first_seconds && r.force_imbalance > tolerance) {
    const double rate = std::log(first_imbalance / r.force_imbalance) / (seconds - first_seconds);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.0f s", std::log(r.force_imbalance / tolerance) / rate);
    left = buffer;
  }
  std::snprintf(text, sizeof text,
                "step %lld  phi %.5f  sigma %.4g %.4g %.4g Pa  z %.3f  force imbalance %.2e  kinetic %.1e  %.0f s, left ~%s",
                static_cast<long long>(e.step_count()), e.solid_fraction(), s(0, 0), s(1, 1), s(2, 2), z,
                r.force_imbalance, r.kinetic_ratio, seconds, left.c_str());
  return text;
}

/// The report's JSON on rank 0 (null elsewhere); printed (as JSON or a table) if `print`.
nlohmann::json run_relax(RelaxCommandOptions& o, bool root, const ReadResult* in_memory, bool print) {
  GRANET_REQUIRE(!o.out.empty(), "relax: --out FILE.h5 is required");
  o.checkpoints.default_path(o.out);
  const dynamics::CheckpointSchedule& checkpoint = o.checkpoints.schedule;
  // The engine is serial: rank 0 runs it; the other ranks have nothing to do.
  if (!root) return nullptr;
  dynamics::RelaxationOptions relaxation = o.engine.relaxation;
  dynamics::RelaxationProgress progress_state;
  std::unique_ptr<dynamics::Engine> engine;
  std::string source = o.packing.path;
  if (o.checkpoints.resume) {
    dynamics::ResumedRelaxation resumed = dynamics::resume_relaxation(checkpoint.path, relaxation);
    engine = std::make_unique<dynamics::Engine>(std::move(resumed.engine));
    relaxation = resumed.options;
    progress_state = resumed.progress;
    source = checkpoint.path;
  } else {
    GRANET_REQUIRE(!o.packing.path.empty(), "relax: a PACKING file is required (or --resume)");
    const ReadResult read = o.packing.read(in_memory);
    if (print)
      for (const std::string& note : read.notes) std::cerr << "note: " << o.packing.path << ": " << note << '\n';
    engine = std::make_unique<dynamics::Engine>(read.packing, o.engine.parameters, o.imposed.control());
  }

  // After the input (a missing checkpoint to resume from is that error), before the run.
  require_writable_outputs({{"--out", o.out}, {"--checkpoint", checkpoint.path}});
  ProgressLine progress(!o.quiet);
  dynamics::Checkpointer checkpointer(checkpoint, dynamics::relaxation_records(relaxation, progress_state));
  checkpointer.attach(*engine);
  double first_imbalance = NAN, first_seconds = 0.0;
  const auto result = dynamics::relax(
      *engine, relaxation,
      [&](const dynamics::Engine& e, const dynamics::EquilibriumReport& r) {
        const double seconds = progress.elapsed();
        if (!std::isfinite(first_imbalance) && std::isfinite(r.force_imbalance)) {
          first_imbalance = r.force_imbalance;
          first_seconds = seconds;
        }
        progress.update(progress_text(e, r, seconds, relaxation.criteria.force, first_imbalance, first_seconds));
      },
      &progress_state);
  progress.finish();

  PackingState state = engine->state();
  state.label = "relaxed";
  dynamics::write_record(relaxation, state);
  dynamics::record_equilibrium(state, result.report, result.converged);
  state.run_texts["source"] = source;
  write_granet_hdf5(o.out, std::vector<PackingState>{state});

  const network::ContactNetwork net = network::build_contact_network(state.packing);
  const network::StateSummary summary = network::summarize(state.packing, net);
  nlohmann::json out = {
      {"converged", result.converged},
      {"steps", engine->step_count()},
      {"seconds", result.seconds},
      {"phi", to_json(summary.solid_fraction)},
      {"z", to_json(summary.coordination)},
      {"z_star", to_json(summary.backbone_coordination)},
      {"x0", to_json(summary.rattler_fraction)},
      {"P", to_json(summary.pressure)},
      {"K0", to_json(summary.k0)},
      {"sigma", to_json(summary.stress)},
      {"force_imbalance", to_json(result.report.force_imbalance)},
      {"torque_imbalance", to_json(result.report.torque_imbalance)},
      {"stress_error", to_json(result.report.stress_error)},
      {"kinetic_ratio", to_json(result.report.kinetic_ratio)},
      {"criteria",
       {{"force", relaxation.criteria.force},
        {"torque", relaxation.criteria.torque},
        {"stress", relaxation.criteria.stress},
        {"kinetic", relaxation.criteria.kinetic}}},
      {"control", engine->control().describe()},
      {"time_step", engine->time_step()},
      {"out", o.out},
  };
  if (print && o.json) std::cout << out.dump(2) << std::endl;
  if (print && !o.json) {
    std::printf("%s: %s after %lld steps (%.2f s)\n", o.out.c_str(), result.converged ? "equilibrium" : "NOT in equilibrium",
                static_cast<long long>(engine->step_count()), result.seconds);
    std::printf("  imposed: %s\n", engine->control().describe().c_str());
    std::printf("  phi %.5f  z %.4f  z* %.4f  x0 %.4f  P %.6g Pa  K0 %.4f\n", summary.solid_fraction, summary.coordination,
                summary.backbone_coordination, summary.rattler_fraction, summary.pressure, summary.k0);
    // Each value beside its criterion, and "NOT met" where it failed.
    auto against = [](double value, double limit, bool met) {
      char text[64];
      std::snprintf(text, sizeof text, met ? "%.2e (< %.0e)" : "%.2e (NOT met: limit %.0e)", value, limit);
      return std::string(text);
    };
    const auto& e = result.report;
    std::printf("  force imbalance %s  torque %s  stress error %s  kinetic %s\n",
                against(e.force_imbalance, relaxation.criteria.force, e.force_met).c_str(),
                against(e.torque_imbalance, relaxation.criteria.torque, e.torque_met).c_str(),
                against(e.stress_error, relaxation.criteria.stress, e.stress_met).c_str(),
                against(e.kinetic_ratio, relaxation.criteria.kinetic, e.kinetic_met).c_str());
  }
  if (!result.converged) {
    if (print)
      std::cerr << "granet: relax: the criteria were not met within " << relaxation.max_steps
                << " steps; the state was written, marked 'not met'\n";
    command_exit_status() = exit_not_converged;
  }
  return out;
}

void declare_relax_options(CLI::App& command, RelaxCommandOptions& o) {
  o.packing.declare(command);
  command.get_option("packing")->required(false);
  o.imposed.declare(command);
  o.engine.declare(command);
  command.add_option("--out", o.out, "Output granet HDF5 file for the equilibrated state")->required();
  o.checkpoints.declare(command);
  command.add_flag("--json", o.json, "Print one JSON object");
  command.add_flag("--quiet", o.quiet, "No progress on stderr");
}

}  // namespace

void register_relax_command(CLI::App& app, const MpiSession& mpi) {
  register_command(app, mpi, "relax", "Take a packing to static equilibrium under an imposed stress (DEM)",
                   declare_relax_options, run_relax);
}

nlohmann::json relax_json(const std::vector<std::string>& args, const ReadResult* in_memory) {
  return command_json("relax", args, in_memory, declare_relax_options, run_relax);
}

}  // namespace granet::apps
