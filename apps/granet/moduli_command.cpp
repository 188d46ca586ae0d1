#include "moduli_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "json_output.hpp"
#include "moduli_analysis.hpp"
#include "packing_options.hpp"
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
  std::printf("  zero modes handled: 3 translations (grounded), %zu two-coordinated grains\n", r.n_two_coordinated);
  std::printf("  physical checks: %s\n", checks_line(a.checks).c_str());
}

/// --all-states: the moduli of every state of the series, one row each (collective).
void run_moduli_all_states(ModuliCommandOptions& options, const MpiSession& mpi) {
  const std::size_t n = options.packing.count_states();
  nlohmann::json rows = nlohmann::json::array();
  if (mpi.is_root() && !options.json)
    std::printf("index,label,sigma11,phi,z_star,K0,C11,C22,C12,C23,C44,C55,B,E1,E2,nu12,nu23,residual,"
                "ti_deviation,VP1,VS1,VP2,VS2,C11_voigt,C22_voigt,C44_voigt,C55_voigt,B_voigt,S_P,S_P_reuss,checks\n");
  for (std::size_t k = 0; k < n; ++k) {
    PackingOptions one = options.packing;
    one.state = static_cast<long>(k);
    const ReadResult read = read_packing(one.path, one.read_options());
    const Analysis a = analyse(one.path + " state " + std::to_string(k), read, options.analysis, options.packing.strict, mpi.is_root());
    if (!mpi.is_root()) continue;
    const std::string& label = read.label;
    if (options.json) {
      nlohmann::json row = to_json(a);
      row["index"] = k;
      row["label"] = label;
      row["source"] = provenance_json(one, read);
      row["contact_law"] = law_json(options.analysis);
      rows.push_back(row);
    } else {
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
  if (mpi.is_root() && options.json) std::cout << rows.dump(2) << std::endl;
}

void run_moduli(ModuliCommandOptions& options, const MpiSession& mpi) {
  if (options.packing.all_states) return run_moduli_all_states(options, mpi);
  const ReadResult read = read_packing(options.packing.path, options.packing.read_options());
  const Analysis a = analyse(options.packing.path, read, options.analysis, options.packing.strict, mpi.is_root());
  if (!mpi.is_root()) return;
  for (const std::string& note : read.notes) std::cerr << "note: " << options.packing.path << ": " << note << '\n';
  if (options.json) {
    nlohmann::json out = to_json(a);
    out["source"] = provenance_json(options.packing, read);
    out["contact_law"] = law_json(options.analysis);
    std::cout << out.dump(2) << std::endl;
  } else {
    print_report(options.packing.path, a);
    std::printf("  source: %s; contact law %s; solver %s%s\n", provenance_line(options.packing, read).c_str(),
                options.analysis.law.c_str(), options.analysis.moduli.method.c_str(),
                options.analysis.moduli.parameter_file.empty() ? "" : (" with " + options.analysis.moduli.parameter_file).c_str());
  }
}

}  // namespace

void register_moduli_command(CLI::App& app, const MpiSession& mpi) {
  auto options = std::make_shared<ModuliCommandOptions>();
  CLI::App* command = app.add_subcommand("moduli", "Elastic moduli by the stiffness-matrix method (seed eq. 10)");
  options->packing.declare(*command);
  options->packing.declare_all_states(*command);
  options->packing.declare_strict(*command);
  command->add_option("--law", options->analysis.law, "Contact law: hertz (eqs. 2-3) or linear (one K_N for all)")
      ->check(CLI::IsMember({"hertz", "linear"}))
      ->capture_default_str();
  command->add_option("--kn", options->analysis.linear_normal_stiffness,
                      "K_N of the linear law [N/m] (default: backbone mean of the Hertz K_N)");
  command->add_option("--solver", options->analysis.moduli.method, "direct (CHOLMOD on rank 0) or iterative (Belos)")
      ->check(CLI::IsMember({"direct", "iterative"}))
      ->capture_default_str();
  command->add_option("--solver-params", options->analysis.moduli.parameter_file,
                      "Teuchos XML ParameterList merged over the defaults (docs/solvers.md)");
  command->add_option("--export-matrices", options->analysis.moduli.export_directory,
                      "Write G, Kloc and K (MatrixMarket) and dofs.txt into this directory");
  command->add_flag("--json", options->json, "Print one JSON object instead of a report");
  command->callback([options, &mpi] { run_moduli(*options, mpi); });
}

}  // namespace granet::apps
