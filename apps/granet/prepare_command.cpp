#include "prepare_command.hpp"

#include <cstdio>
#include <iostream>

#include "checkpoint_options.hpp"
#include "exit_status.hpp"
#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/preparation.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"
#include "command_forms.hpp"
#include "json_output.hpp"
#include "progress_line.hpp"
#include "writable_outputs.hpp"

namespace granet::apps {
namespace {

struct PrepareCommandOptions {
  dynamics::PreparationOptions preparation;
  MaterialOverride material;
  std::string out;
  CheckpointOptions checkpoints;
  bool json = false;
  bool quiet = false;
  /// The options of one protocol only, refused with another state rather than ignored (flags:
  /// the parsed CLI::App may be gone when the command runs, as in the Python module).
  bool dilation_given = false, agitation_given = false, axial_dilation_given = false;
  /// The frictionless stages' route: FIRE (the default, also --minimise) or the damped dynamics.
  bool damped_dynamics = false;
};

/// An option given with a state whose protocol has no use for it is bad input.
void require_state_options(const PrepareCommandOptions& o) {
  const std::string& state = o.preparation.state;
  const bool dl = state == "DLi" || state == "DLo";
  GRANET_REQUIRE(!o.dilation_given || dl, "prepare: --dilation applies to the DL states (DLi, DLo) only, not " + state);
  GRANET_REQUIRE(!o.agitation_given || dl, "prepare: --agitation applies to the DL states (DLi, DLo) only, not " + state);
  GRANET_REQUIRE(!o.axial_dilation_given || state == "DLo", "prepare: --axial-dilation applies to DLo only, not " + state);
}

/// The report's JSON on rank 0 (null elsewhere); printed (as JSON or a table) if `print`.
nlohmann::json run_prepare(PrepareCommandOptions& o, bool root, const ReadResult* /*prepare reads no packing*/, bool print) {
  require_state_options(o);
  o.preparation.minimise = !o.damped_dynamics;
  if (!root) return nullptr;  // the DEM is serial
  o.checkpoints.default_path(o.out);
  require_writable_outputs({{"--out", o.out}, {"--checkpoint", o.checkpoints.schedule.path}});
  GRANET_REQUIRE(o.preparation.n >= 10, "prepare: --n must be at least 10");
  o.material.apply(o.preparation.material);
  o.preparation.material.validate();
  ProgressLine progress(!o.quiet);
  const auto result = dynamics::prepare(o.preparation, [&](const std::string& stage, const dynamics::Engine& e,
                                                           const dynamics::EquilibriumReport& r) {
    char text[320];
    const Eigen::Matrix3d& s = e.stress();
    std::snprintf(text, sizeof text,
                  "%s %s: step %lld  phi %.5f  sigma %.4g %.4g %.4g Pa  z %.3f  force imbalance %.2e  torque %.1e  "
                  "stress error %.1e  kinetic %.1e  %.0f s",
                  o.preparation.state.c_str(), stage.c_str(), static_cast<long long>(e.step_count()), e.solid_fraction(),
                  s(0, 0), s(1, 1), s(2, 2), 2.0 * r.contacts / static_cast<double>(e.n_grains()), r.force_imbalance,
                  r.torque_imbalance, r.stress_error, r.kinetic_ratio, progress.elapsed());
    progress.update(text);
  }, o.checkpoints.protocol());
  progress.finish();
  write_granet_hdf5(o.out, std::vector<PackingState>{result.state});
  const network::ContactNetwork net = network::build_contact_network(result.state.packing);
  const network::StateSummary summary = network::summarize(result.state.packing, net);
  double seconds = 0.0;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : result.stages) {
    seconds += s.seconds;
    stages.push_back({{"name", s.name}, {"description", s.description}, {"friction", s.friction}, {"steps", s.steps},
                      {"seconds", s.seconds}, {"converged", s.converged}, {"phi", s.solid_fraction}});
  }
  const nlohmann::json out = {{"state", o.preparation.state}, {"n", o.preparation.n}, {"seed", o.preparation.seed},
                              {"converged", result.converged}, {"phi", to_json(summary.solid_fraction)},
                              {"z", to_json(summary.coordination)}, {"z_star", to_json(summary.backbone_coordination)},
                              {"x0", to_json(summary.rattler_fraction)}, {"K0", to_json(summary.k0)},
                              {"c2", to_json(summary.c2)}, {"f2", to_json(summary.f2)}, {"P", to_json(summary.pressure)},
                              {"sigma", to_json(summary.stress)}, {"force_imbalance", to_json(summary.force_imbalance)},
                              {"stages", stages}, {"seconds", seconds}, {"out", o.out}};
  if (print && o.json) std::cout << out.dump(2) << std::endl;
  if (print && !o.json) {
    std::printf("%s: %s, %zu grains, seed %llu, %s in %.1f s\n", o.out.c_str(), o.preparation.state.c_str(),
                o.preparation.n, static_cast<unsigned long long>(o.preparation.seed),
                result.converged ? "equilibrium" : "NOT in equilibrium", seconds);
    for (const auto& s : result.stages)
      std::printf("  %-10s mu %.2g  %9lld steps %7.1f s  phi %.5f  %s\n", s.name.c_str(), s.friction,
                  static_cast<long long>(s.steps), s.seconds, s.solid_fraction, s.converged ? "met" : "NOT met");
    std::printf("  phi %.4f  z %.3f  z* %.3f  x0 %.3f  K0 %.3f  c2 %.4f  f2 %.4f  sigma11 %.5g Pa\n", summary.solid_fraction,
                summary.coordination, summary.backbone_coordination, summary.rattler_fraction, summary.k0, summary.c2,
                summary.f2, summary.stress(0, 0));
  }
  if (!result.converged) command_exit_status() = exit_not_converged;
  return out;
}

void declare_prepare_options(CLI::App& command, PrepareCommandOptions& o) {
  auto& p = o.preparation;
  command.add_option("--state", p.state, "DHi, DHo, DLi, DLo, LLi or LLo")
      ->required()
      ->check(CLI::IsMember(dynamics::preparation_states()));
  command.add_option("--n", p.n, "Number of grains")->capture_default_str();
  command.add_option("--seed", p.seed, "Seed of the random gas (and of the agitation)")->capture_default_str();
  command.add_option("--out", o.out, "Output granet HDF5 file")->required();
  command.add_option("--sigma1", p.sigma1, "Stress of the final state [Pa]")->capture_default_str();
  command.add_option("--inertia", p.inertia, "Inertia number capping the assembly's strain rate")->capture_default_str();
  command.add_option("--dilation", p.dilation, "DL: dilation of the frictionless dense state")
      ->capture_default_str()
      ->each([&o](const std::string&) { o.dilation_given = true; });
  command.add_option("--agitation", p.agitation, "DL: rms grain velocity, in <D> x the strain-rate cap")
      ->capture_default_str()
      ->each([&o](const std::string&) { o.agitation_given = true; });
  command.add_flag("--axial-dilation", p.axial_dilation,
                   "DLo: dilate along axis 1 only (the former DLo) instead of along every axis")
      ->each([&o](const std::string&) { o.axial_dilation_given = true; });
  command.add_flag("--fixed-shear", p.fixed_shear,
                   "Hold the shear strains (the cell does not tilt) instead of imposing zero shear stress");
  command.add_option("--d1", p.smallest_diameter, "Smallest diameter D1 [m] (diameters in [D1, 1.2 D1])")
      ->capture_default_str();
  command.add_option("--gas-fraction", p.gas_solid_fraction, "Solid fraction of the initial gas")->capture_default_str();
  // --global-damping: the former name, kept as an alias.
  command.add_option("--local-damping,--global-damping", p.parameters.local_damping,
                     "Cundall's local damping of frictionless stages")
      ->capture_default_str();
  // --minimise chose FIRE before it was the default; it is still taken.
  CLI::Option* dynamics_flag = command.add_flag(
      "--damped-dynamics", o.damped_dynamics,
      "Frictionless stages (DH's, DL's first) compressed and settled by damped dynamics, the route until 24 December 2026, instead of minimised by FIRE 2.0 from the gas on");
  command.add_flag("--minimise", "Frictionless stages minimised by FIRE 2.0 (the default)")->excludes(dynamics_flag);
  command.add_option("--settling-damping", p.settling_damping, "Cundall damping of frictionless stages once jammed (with --damped-dynamics)")
      ->capture_default_str();
  command.add_option("--frictional-damping", p.frictional_damping, "Cundall damping of stages with friction")
      ->capture_default_str();
  command.add_flag("--no-unloading-rescale{false}", p.parameters.tangential_unloading_rescale,
                   "Keep the tangential force when a contact unloads instead of scaling it by K_T,new/K_T,old");
  command.add_option("--dt-fraction", p.parameters.time_step_fraction, "Time step as a fraction of min sqrt(m*/K_N)")
      ->capture_default_str();
  command.add_option("--cell-mass", p.parameters.cell_mass_factor, "Cell inertia, in units of the total grain mass")
      ->capture_default_str();
  command.add_option("--cell-damping", p.parameters.cell_damping, "Cell damping, fraction of critical")
      ->capture_default_str();
  command.add_option("--threads", p.parameters.threads, "Threads of the force loop; 0 = 1 (a second thread pays only on dense fixed-cell or minimised runs, docs/benchmarks.md; bitwise reproducible for a given count)")
      ->capture_default_str();
  command.add_option("--force-tol", p.criteria.force, "Equilibrium: max |net force| / <F_N>")->capture_default_str();
  command.add_option("--max-steps", p.max_steps_per_stage, "Give up a stage after this many steps")->capture_default_str();
  command.add_option("--E", o.material.youngs_modulus, "Young's modulus of the grains [Pa] (default 70e9)");
  command.add_option("--nu", o.material.poisson_ratio, "Poisson's ratio (default 0.3)");
  command.add_option("--mu", o.material.friction, "Friction coefficient of the final state (default 0.3)");
  command.add_option("--density", o.material.density, "Grain density [kg/m^3] (default 2500)");
  o.checkpoints.declare(command);
  command.add_flag("--json", o.json, "Print one JSON object");
  command.add_flag("--quiet", o.quiet, "No progress on stderr");
}

}  // namespace

void register_prepare_command(CLI::App& app, const MpiSession& mpi) {
  register_command(app, mpi, "prepare", "Make one of the seed's initial states from a granular gas (DEM)",
                   declare_prepare_options, run_prepare);
}

nlohmann::json prepare_json(const std::vector<std::string>& args) {
  return command_json("prepare", args, nullptr, declare_prepare_options, run_prepare);
}

}  // namespace granet::apps
