#include "floppy_command.hpp"

#include <cstdio>
#include <iostream>

#include "granet/network/contact_network.hpp"
#include "granet/solvers/network_modes.hpp"
#include "command_forms.hpp"
#include "json_output.hpp"
#include "mode_options.hpp"
#include "packing_options.hpp"
#include "provenance.hpp"
#include "state_checks.hpp"

namespace granet::apps {
namespace {

struct FloppyCommandOptions {
  PackingOptions packing;
  ModeCommandOptions common;
  bool json = false;
};

std::vector<std::int64_t> ids_of(const Packing& packing, const std::vector<std::size_t>& grains) {
  std::vector<std::int64_t> ids;
  ids.reserve(grains.size());
  for (std::size_t g : grains) ids.push_back(packing.id[g]);
  return ids;
}

nlohmann::json to_json(const Packing& packing, const solvers::FloppyReport& f) {
  nlohmann::json mechanisms = nlohmann::json::array();
  for (const auto& m : f.mechanism_clusters) mechanisms.push_back({{"grains", ids_of(packing, m.grains)}, {"dimension", m.dimension}});
  return {
      {"zero_modes", f.zero_modes},
      {"translations", f.translations},
      {"springless", f.springless},
      {"one_contact", f.one_contact},
      {"two_contact", f.two_contact},
      {"mechanisms", f.mechanisms},
      {"hyperstaticity", f.hyperstaticity},
      {"grains",
       {{"springless", ids_of(packing, f.springless_grains)},
        {"one_contact", ids_of(packing, f.one_contact_grains)},
        {"two_contact", ids_of(packing, f.two_contact_grains)},
        {"other_local", ids_of(packing, f.other_local_grains)},
        {"mechanisms", mechanisms}}},
      {"modes_by_kind",
       {{"springless", f.springless_modes},
        {"translations", f.translations},
        {"one_contact", f.one_contact_modes},
        {"two_contact", f.two_contact_modes},
        {"other_local", f.other_local_modes},
        {"mechanisms", f.mechanisms}}},
      {"network_grains", f.network_grains},
      {"contacts", f.contacts},
      {"constraints", f.constraints},
      {"unknowns", f.unknowns},
      {"coordination", f.coordination},
      {"isostatic_coordination", f.isostatic_coordination},
      {"hyperstaticity_per_grain", f.network_grains > 0 ? static_cast<double>(f.hyperstaticity) / f.network_grains : 0.0},
      {"kernel_complete", f.kernel_complete},
      {"springs", f.springs},
      {"frictionless", f.frictionless},
      {"method", f.method},
      {"method_reason", f.method_reason},
  };
}

void print_report(const std::string& path, const Packing& packing, const solvers::FloppyReport& f) {
  std::printf("%s: floppy modes, springs %s%s\n", path.c_str(), f.springs.c_str(), f.frictionless ? ", normal springs only" : "");
  std::printf("  grains %zu, in the network %zu, contacts %zu, z* %.4f (isostatic %.0f)\n", packing.n_grains(),
              f.network_grains, f.contacts, f.coordination, f.isostatic_coordination);
  std::printf("  zero modes %zu%s\n", f.zero_modes, f.kernel_complete ? "" : " (at least: the search did not reach a non-zero mode)");
  std::printf("    no spring      %6zu grains  %7zu modes%s\n", f.springless, f.springless_modes,
              f.springs == "backbone" ? " (rattlers)" : " (isolated)");
  std::printf("    one contact    %6zu grains  %7zu modes\n", f.one_contact, f.one_contact_modes);
  std::printf("    two contacts   %6zu grains  %7zu modes\n", f.two_contact, f.two_contact_modes);
  if (f.other_local_modes > 0) std::printf("    other local    %6zu grains  %7zu modes\n", f.other_local_grains.size(), f.other_local_modes);
  std::printf("    translations                  %7zu modes\n", f.translations);
  std::printf("    mechanisms     %6zu clusters %6zu modes\n", f.mechanism_clusters.size(), f.mechanisms);
  for (std::size_t k = 0; k < f.mechanism_clusters.size() && k < 10; ++k) {
    const auto& m = f.mechanism_clusters[k];
    std::printf("      %zu mode(s) moving %zu grain(s):", m.dimension, m.grains.size());
    for (std::size_t g = 0; g < m.grains.size() && g < 12; ++g) std::printf(" %lld", static_cast<long long>(packing.id[m.grains[g]]));
    std::printf("%s\n", m.grains.size() > 12 ? " ..." : "");
  }
  std::printf("  hyperstaticity h = %zu constraints - %zu unknowns + %zu zero modes of K~ = %lld (%.4f per grain)\n",
              f.constraints, f.unknowns, f.zero_modes - f.springless_modes, f.hyperstaticity,
              f.network_grains > 0 ? static_cast<double>(f.hyperstaticity) / f.network_grains : 0.0);
  std::printf("  method %s\n", f.method.c_str());
}

/// The report's JSON on rank 0 (null elsewhere); printed (as JSON or a report) if `print`.
nlohmann::json run_floppy(FloppyCommandOptions& options, bool root, const ReadResult* in_memory, bool print) {
  const ReadResult read = options.packing.read(in_memory);
  const CheckedNetwork checked = checked_network(options.packing.path, read, options.packing.strict, root && print);
  const network::ContactNetwork& net = checked.network;
  solvers::ModesOptions modes = options.common.modes();
  modes.nev = 1;  // the kernel is confirmed once the search reaches one non-zero mode
  const solvers::NetworkModes a =
      solvers::analyse_network_modes(MPI_COMM_WORLD, read.packing, net, options.common.vibration(true), modes);
  if (!root) return nullptr;
  if (print)
    for (const std::string& note : read.notes) std::cerr << "note: " << options.packing.path << ": " << note << '\n';
  nlohmann::json out = to_json(read.packing, a.floppy);
  out["checks"] = checks_json(checked.checks);
  out["source"] = provenance_json(options.packing, read);
  out["settings"] = options.common.settings_json();
  if (print && options.json) {
    std::cout << out.dump(2) << std::endl;
  } else if (print) {
    print_report(options.packing.path, read.packing, a.floppy);
    std::printf("  source: %s\n", provenance_line(options.packing, read).c_str());
  }
  return out;
}

void declare_floppy_options(CLI::App& command, FloppyCommandOptions& options) {
  options.packing.declare(command);
  options.packing.declare_strict(command);
  options.common.declare(command);
  command.add_flag("--json", options.json, "Print one JSON object instead of a report");
}

}  // namespace

void register_floppy_command(CLI::App& app, const MpiSession& mpi) {
  register_command(app, mpi, "floppy", "Floppy modes: zero modes by kind, mechanisms, hyperstaticity",
                   declare_floppy_options, run_floppy);
}

nlohmann::json floppy_json(const std::vector<std::string>& args, const ReadResult* in_memory) {
  return command_json("floppy", args, in_memory, declare_floppy_options, run_floppy);
}

}  // namespace granet::apps
