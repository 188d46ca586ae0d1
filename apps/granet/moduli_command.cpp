#include "moduli_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "command_forms.hpp"
#include "json_output.hpp"
#include "moduli_analysis.hpp"
#include "packing_options.hpp"
#include "part_read.hpp"
#include "peak_memory.hpp"
#include "provenance.hpp"
#include "state_checks.hpp"

namespace granet::apps {
namespace {

struct ModuliCommandOptions {
  PackingOptions packing;
  AnalysisOptions analysis;
  bool json = false;
};

void print_report(const std::string& path, const Analysis& a) {
  const auto& r = a.report;
  std::printf("%s: elastic moduli, Voigt notation (11 22 33 23 31 12), engineering shear, Pa\n", path.c_str());
  std::printf("  grains %zu (backbone %zu), contacts %zu, z* %.4g, phi %.4g, P %.4g Pa, K0 %.4g\n", a.state.n_grains,
              r.n_nodes, r.n_contacts, a.state.backbone_coordination, a.state.solid_fraction, a.state.pressure,
              a.state.k0);
  std::printf("  C =\n");
  for (int i = 0; i < 6; ++i) {
    std::printf("   ");
    for (int j = 0; j < 6; ++j) std::printf(" %12.5e", r.moduli(i, j));
    std::printf("\n");
  }
  const auto& t = a.ti;
  std::printf("  transversely isotropic about axis 1 (deviation %.2e):\n", t.deviation);
  std::printf("    C11 %.5e  C22 %.5e  C12 %.5e  C23 %.5e  C44 %.5e  C55 %.5e\n", t.c11, t.c22, t.c12, t.c23, t.c44,
              t.c55);
  std::printf("    Voigt (k/Omega): C11 %.5e  C22 %.5e  C44 %.5e  C55 %.5e\n", r.voigt(0, 0),
              0.5 * (r.voigt(1, 1) + r.voigt(2, 2)), r.voigt(3, 3), 0.5 * (r.voigt(4, 4) + r.voigt(5, 5)));
  const auto& d = a.derived;
  std::printf("  B %.5e (Voigt %.5e)  E1 %.5e  E2 %.5e  nu12 %.4f  nu23 %.4f\n", d.bulk, a.voigt_bulk, d.young1,
              d.young2, d.poisson12, d.poisson23);
  std::printf("  S_P %.5e 1/Pa (Reuss estimate %.5e, its closed form %.5e)\n", d.proportional_compliance,
              a.direct.reuss_compliance, a.estimates.proportional_compliance);
  std::printf("  velocities [m/s]: VP1 %.1f  VP2 %.1f  VS1 %.1f  VS2 %.1f\n", d.vp1, d.vp2, d.vs1, d.vs2);
  std::printf("  solver %s on %d rank(s): residual %.2e, symmetry error %.2e, %.3f s (assembly %.3f s)\n",
              r.solve.name.c_str(), r.ranks, r.solve.residual, r.symmetry_error, r.total_seconds, r.assembly_seconds);
  std::printf("  solver choice: %s (%s)\n", r.solver_choice.c_str(), r.solver_reason.c_str());
  std::printf("  zero modes handled: 3 translations (grounded), %zu two-coordinated grains\n", r.n_two_coordinated);
  std::printf("  physical checks: %s\n", checks_line(a.checks).c_str());
}
/// --all-states: the moduli of every state of the series, one row each (collective; the rows
/// on rank 0, printed if `print`).
nlohmann::json run_moduli_all_states(ModuliCommandOptions& options, bool root, bool print) {
  const std::size_t n = options.packing.count_states();
  nlohmann::json rows = nlohmann::json::array();
  if (root && print && !options.json)
    std::printf("index,label,sigma11,phi,z_star,K0,C11,C22,C12,C23,C44,C55,B,E1,E2,nu12,nu23,residual,"
                "ti_deviation,VP1,VS1,VP2,VS2,C11_voigt,C22_voigt,C44_voigt,C55_voigt,B_voigt,S_P,S_P_reuss,checks\n");
  for (std::size_t k = 0; k < n; ++k) {
    PackingOptions one = options.packing;
    one.state = static_cast<long>(k);
    PartRead part = read_for_network(one, network_held(options.analysis));
    const ReadResult& read = part.read;
    const Analysis a = analyse(one.path + " state " + std::to_string(k), read, options.analysis, options.packing.strict,
                               root && print, part.built_network());
    if (!root) continue;
    const std::string& label = read.label;
    nlohmann::json row = to_json(a);
    row["index"] = k;
    row["label"] = label;
    row["source"] = provenance_json(one, read);
    row["contact_law"] = law_json(options.analysis, a.report);
    rows.push_back(row);
    if (print && !options.json) {
      const auto& t = a.ti;
      const auto& d = a.derived;
      const auto& v = a.report.voigt;
      std::printf("%zu,\"%s\",%.10g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.6g,%.6g,%.3g,"
                  "%.4g,%.6g,%.6g,%.6g,%.6g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%s\n",
                  k, label.c_str(), a.state.stress(0, 0), a.state.solid_fraction, a.state.backbone_coordination,
                  a.state.k0, t.c11, t.c22, t.c12, t.c23, t.c44, t.c55, d.bulk, d.young1, d.young2, d.poisson12,
                  d.poisson23, a.report.solve.residual, t.deviation, d.vp1, d.vs1, d.vp2, d.vs2, v(0, 0),
                  0.5 * (v(1, 1) + v(2, 2)), v(3, 3), 0.5 * (v(4, 4) + v(5, 5)), a.voigt_bulk,
                  d.proportional_compliance, a.direct.reuss_compliance, checks_field(a.checks).c_str());
    }
  }
  if (root && print && options.json) std::cout << rows.dump(2) << std::endl;
  return root ? rows : nlohmann::json();
}

/// The report's JSON on rank 0 (null elsewhere); printed (as JSON or a report) if `print`.
nlohmann::json run_moduli(ModuliCommandOptions& options, bool root, const ReadResult* in_memory, bool print) {
  // Each rank reads only the stored contacts of the network it will hold.
  options.packing.keep_contacts_of = stored_contacts_for(network_held(options.analysis));
  if (options.packing.all_states && !in_memory) return run_moduli_all_states(options, root, print);
  // On two or more ranks, each reads its own grains of a granet HDF5 file only.
  PartRead part = read_for_network(options.packing, network_held(options.analysis), in_memory);
  const ReadResult& read = part.read;
  const Analysis a = analyse(options.packing.path, read, options.analysis, options.packing.strict, root && print,
                             part.built_network());
  // Collective, as the analysis was (on the communicator of compute_moduli).
  const PeakMemory memory = peak_memory(MPI_COMM_WORLD);
  if (!root) return nullptr;
  if (print)
    for (const std::string& note : read.notes) std::cerr << "note: " << options.packing.path << ": " << note << '\n';
  nlohmann::json out = to_json(a);
  out["source"] = provenance_json(options.packing, read);
  out["contact_law"] = law_json(options.analysis, a.report);
  const double per_grain = memory.all_ranks_bytes / static_cast<double>(a.state.n_grains);
  out["memory"] = {{"peak_bytes_largest_rank", memory.largest_rank_bytes},
                   {"peak_bytes_all_ranks", memory.all_ranks_bytes},
                   {"peak_bytes_per_grain", per_grain}};
  if (print && options.json) {
    std::cout << out.dump(2) << std::endl;
  } else if (print) {
    print_report(options.packing.path, a);
    std::printf("  peak memory: %.1f MB on the largest of %d rank(s), %.1f MB in all, %.2f kB a grain\n",
                memory.largest_rank_bytes / 1e6, memory.ranks, memory.all_ranks_bytes / 1e6,
                per_grain / 1e3);
    std::printf("  source: %s; contact law %s; solver %s%s\n", provenance_line(options.packing, read).c_str(),
                options.analysis.law.c_str(), a.report.solver_choice.c_str(),
                options.analysis.moduli.parameter_file.empty() ? "" : (" with " + options.analysis.moduli.parameter_file).c_str());
  }
  return out;
}

void declare_moduli_options(CLI::App& command, ModuliCommandOptions& options) {
  options.packing.declare(command);
  options.packing.declare_all_states(command);
  options.packing.declare_strict(command);
  command.add_option("--law", options.analysis.law, "Contact law: hertz (eqs. 2-3) or linear (one K_N for all)")
      ->check(CLI::IsMember({"hertz", "linear"}))
      ->capture_default_str();
  command.add_option("--kn", options.analysis.linear_normal_stiffness,
                     "K_N of the linear law [N/m] (default: backbone mean of the Hertz K_N)");
  command.add_option("--solver", options.analysis.moduli.method,
                     "auto (CHOLMOD where it fits, else multigrid), direct (CHOLMOD on rank 0), mumps (MUMPS, "
                     "distributed), multigrid (block CG with rigid-body MueLu, distributed) or iterative (Belos as "
                     "the XML file sets it)")
      ->check(CLI::IsMember({"auto", "direct", "iterative", "multigrid", "mumps"}))
      ->capture_default_str();
  command.add_option("--solver-params", options.analysis.moduli.parameter_file,
                     "Teuchos XML ParameterList merged over the defaults (docs/solvers.md)");
  command.add_option("--export-matrices", options.analysis.moduli.export_directory,
                     "Write G, Kloc and K (MatrixMarket) and dofs.txt into this directory");
  command.add_flag("--json", options.json, "Print one JSON object instead of a report");
}

}  // namespace

void register_moduli_command(CLI::App& app, const MpiSession& mpi) {
  register_command(app, mpi, "moduli", "Elastic moduli by the stiffness-matrix method (seed eq. 10)",
                   declare_moduli_options, run_moduli);
}

nlohmann::json moduli_json(const std::vector<std::string>& args, const ReadResult* in_memory) {
  return command_json("moduli", args, in_memory, declare_moduli_options, run_moduli);
}

}  // namespace granet::apps
