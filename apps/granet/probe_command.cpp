#include "probe_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "engine_options.hpp"
#include "exit_status.hpp"
#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/probe.hpp"
#include "json_output.hpp"
#include "packing_options.hpp"

namespace granet::apps {
namespace {

struct ProbeCommandOptions {
  PackingOptions packing;
  EngineOptions engine;
  double amplitude = 1e-6;
  bool slip = false;
  bool json = false;
};

void run_probe(const ProbeCommandOptions& o, const MpiSession& mpi) {
  if (!mpi.is_root()) return;  // the DEM is serial
  const ReadResult read = read_packing(o.packing.path, o.packing.read_options());
  for (const std::string& note : read.notes) std::cerr << "note: " << o.packing.path << ": " << note << '\n';
  GRANET_REQUIRE(std::isfinite(o.amplitude) && o.amplitude > 0.0 && o.amplitude < 1e-2,
                 "probe: --amplitude must lie in (0, 1e-2)");
  dynamics::ProbeOptions options;
  options.amplitude = o.amplitude;
  options.sliding = o.slip;
  options.parameters = o.engine.parameters;
  options.relaxation = o.engine.relaxation;
  const dynamics::ProbeResult r = dynamics::probe_moduli(read.packing, options);
  const double symmetry = (r.moduli - r.moduli.transpose()).cwiseAbs().maxCoeff() / r.moduli.cwiseAbs().maxCoeff();
  if (o.json) {
    const nlohmann::json out = {{"C", to_json(r.moduli)},
                                {"amplitude", o.amplitude},
                                {"sliding", o.slip},
                                {"sliding_contacts", r.sliding_contacts},
                                {"converged", r.converged},
                                {"symmetry_error", symmetry},
                                {"steps", r.steps},
                                {"seconds", r.seconds}};
    std::cout << out.dump(2) << std::endl;
  } else {
    std::printf("%s: moduli by strain probes of +-%.1e (%s), Voigt notation, Pa\n", o.packing.path.c_str(), o.amplitude,
                o.slip ? "contacts may slide" : "no sliding");
    for (int i = 0; i < 6; ++i) {
      std::printf("   ");
      for (int j = 0; j < 6; ++j) std::printf(" %12.5e", r.moduli(i, j));
      std::printf("\n");
    }
    std::printf("  symmetry error %.2e, sliding contacts %zu, %lld steps, %.2f s%s\n", symmetry, r.sliding_contacts,
                static_cast<long long>(r.steps), r.seconds, r.converged ? "" : ", NOT all relaxations converged");
  }
  if (!r.converged) command_exit_status() = exit_not_converged;
}

}  // namespace

void register_probe_command(CLI::App& app, const MpiSession& mpi) {
  auto o = std::make_shared<ProbeCommandOptions>();
  const dynamics::ProbeOptions defaults;
  o->engine.parameters = defaults.parameters;
  o->engine.relaxation = defaults.relaxation;
  CLI::App* command = app.add_subcommand("probe", "Moduli by +-epsilon strain probes of the DEM (cross-check of moduli)");
  o->packing.declare(*command);
  o->engine.declare(*command);
  command->add_option("--amplitude", o->amplitude, "Strain amplitude epsilon")->capture_default_str();
  auto* slip = command->add_flag("--slip", o->slip, "Contacts slide at the packing's mu during the probes");
  command->add_flag("--no-slip", [o](std::int64_t) { o->slip = false; }, "Contacts cannot slide (default)")->excludes(slip);
  command->add_flag("--json", o->json, "Print one JSON object");
  command->callback([o, &mpi] { run_probe(*o, mpi); });
}

}  // namespace granet::apps
