#include "moduli_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"
#include "granet/solvers/direct_estimates.hpp"
#include "granet/solvers/elastic_analysis.hpp"
#include "granet/solvers/estimates.hpp"
#include "granet/solvers/moduli.hpp"
#include "json_output.hpp"
#include "packing_options.hpp"
#include "provenance.hpp"
#include "state_checks.hpp"

namespace granet::apps {
namespace {

struct ModuliCommandOptions {
  PackingOptions packing;
  std::string law = "hertz";
  std::optional<double> linear_normal_stiffness;
  solvers::ModuliOptions moduli;
  bool json = false;
};

struct Analysis {
  network::StateSummary state;
  solvers::ModuliReport report;
  solvers::TransverseModuli ti;
  solvers::DerivedModuli derived;
  double voigt_bulk = 0;
  solvers::DirectEstimates direct;  ///< the estimates by their definitions
  solvers::ClosedFormEstimates estimates;
  std::vector<network::PhysicalCheck> checks;
};

nlohmann::json to_json(const Analysis& a) {
  const auto& t = a.ti;
  const auto& d = a.derived;
  const auto& e = a.estimates;
  const auto& r = a.report;
  const double reduce = r.mean_contact_diameter / r.mean_normal_stiffness;  // eq. (39)
  nlohmann::json out = {
      {"C", apps::to_json(r.moduli)},
      {"C_voigt", apps::to_json(r.voigt)},
      {"C_voigt_common_spin", apps::to_json(a.direct.voigt_common_spin)},
      {"moduli", {{"C11", t.c11}, {"C22", t.c22}, {"C12", t.c12}, {"C23", t.c23}, {"C44", t.c44}, {"C55", t.c55}}},
      {"ti_deviation", t.deviation},
      {"B", d.bulk},
      {"B_voigt", a.voigt_bulk},
      {"E1", d.young1},
      {"E2", d.young2},
      {"nu12", d.poisson12},
      {"nu23", d.poisson23},
      {"S_P", d.proportional_compliance},
      {"S_P_reuss", apps::to_json(a.direct.reuss_compliance)},
      {"velocities", {{"VP1", d.vp1}, {"VP2", d.vp2}, {"VS1", d.vs1}, {"VS2", d.vs2}}},
      {"symmetry_error", r.symmetry_error},
      {"state", apps::to_json(a.state)},
      {"checks", checks_json(a.checks)},
      {"solver",
       {{"name", r.solve.name},
        {"choice", r.solver_choice},
        {"reason", r.solver_reason},
        {"ranks", r.ranks},
        {"residual", r.solve.residual},
        {"seconds", r.total_seconds},
        {"iterations", r.solve.iterations},
        {"assembly_seconds", r.assembly_seconds},
        {"setup_seconds", r.solve.setup_seconds},
        {"solve_seconds", r.solve.solve_seconds}}},
      {"zero_modes", {{"translations", 3}, {"two_coordinated", r.n_two_coordinated}}},
      {"n_dofs", r.n_dofs},
      {"n_backbone_grains", r.n_nodes},
      {"reduced_moduli",
       {{"c11", t.c11 * reduce}, {"c22", t.c22 * reduce}, {"c12", t.c12 * reduce}, {"c23", t.c23 * reduce}}},
      {"mean_normal_stiffness", r.mean_normal_stiffness},
      {"estimates",
       {{"C0", apps::to_json(e.c0)},
        {"D_tilde", apps::to_json(e.d_tilde)},
        {"Z_1_3", apps::to_json(e.z13)},
        {"Z_5_3_tilde", apps::to_json(e.z53_tilde)},
        {"C11", apps::to_json(e.c11)},
        {"C22", apps::to_json(e.c22)},
        {"C12", apps::to_json(e.c12)},
        {"C23", apps::to_json(e.c23)},
        {"C44", apps::to_json(e.c44)},
        {"C55", apps::to_json(e.c55)},
        {"C55_without_spin", apps::to_json(e.c55_affine)},
        {"B", apps::to_json(e.bulk)},
        {"S_P_reuss", apps::to_json(e.proportional_compliance)},
        {"K0_first_order", apps::to_json(e.k0_first_order)}}},
  };
  return out;
}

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

/// The contact law and the solver settings a result was computed with (`solver`: the one used,
/// after --solver auto chose).
nlohmann::json law_json(const ModuliCommandOptions& options, const solvers::ModuliReport& report) {
  nlohmann::json law = {{"name", options.law}, {"solver", report.solver_choice},
                        {"solver_parameters", options.moduli.parameter_file}};
  if (options.linear_normal_stiffness) law["K_N"] = *options.linear_normal_stiffness;
  return law;
}

/// `warn`: print the failed physical checks (rank 0).
Analysis analyse(const std::string& path, const ReadResult& read, ModuliCommandOptions& options, bool warn) {
  CheckedNetwork checked = checked_network(path, read, options.packing.strict, warn);
  const network::ContactNetwork& net = checked.network;
  Analysis a;
  a.state = checked.summary;
  a.checks = std::move(checked.checks);
  options.moduli.contact_law.law = network::parse_contact_law(options.law);
  options.moduli.contact_law.linear_normal_stiffness = options.linear_normal_stiffness;
  a.report = solvers::compute_moduli(MPI_COMM_WORLD, read.packing, net, options.moduli);
  a.ti = solvers::transversely_isotropic(a.report.moduli);
  const double effective_density = read.packing.material.density * a.state.solid_fraction * (1.0 - a.state.rattler_fraction);
  a.derived = solvers::derive(a.ti, a.state.k0, effective_density);
  a.voigt_bulk = a.report.voigt.topLeftCorner<3, 3>().sum() / 9.0;
  a.direct = solvers::direct_estimates(read.packing, net, options.moduli.contact_law, a.state.stress);
  a.estimates = solvers::closed_form_estimates(read.packing, net, a.state);
  return a;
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
    const Analysis a = analyse(one.path + " state " + std::to_string(k), read, options, mpi.is_root());
    if (!mpi.is_root()) continue;
    const std::string& label = read.label;
    if (options.json) {
      nlohmann::json row = to_json(a);
      row["index"] = k;
      row["label"] = label;
      row["source"] = provenance_json(one, read);
      row["contact_law"] = law_json(options, a.report);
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
  const Analysis a = analyse(options.packing.path, read, options, mpi.is_root());
  if (!mpi.is_root()) return;
  for (const std::string& note : read.notes) std::cerr << "note: " << options.packing.path << ": " << note << '\n';
  if (options.json) {
    nlohmann::json out = to_json(a);
    out["source"] = provenance_json(options.packing, read);
    out["contact_law"] = law_json(options, a.report);
    std::cout << out.dump(2) << std::endl;
  } else {
    print_report(options.packing.path, a);
    std::printf("  source: %s; contact law %s; solver %s%s\n", provenance_line(options.packing, read).c_str(),
                options.law.c_str(), a.report.solver_choice.c_str(),
                options.moduli.parameter_file.empty() ? "" : (" with " + options.moduli.parameter_file).c_str());
  }
}

}  // namespace

void register_moduli_command(CLI::App& app, const MpiSession& mpi) {
  auto options = std::make_shared<ModuliCommandOptions>();
  CLI::App* command = app.add_subcommand("moduli", "Elastic moduli by the stiffness-matrix method (seed eq. 10)");
  options->packing.declare(*command);
  options->packing.declare_all_states(*command);
  options->packing.declare_strict(*command);
  command->add_option("--law", options->law, "Contact law: hertz (eqs. 2-3) or linear (one K_N for all)")
      ->check(CLI::IsMember({"hertz", "linear"}))
      ->capture_default_str();
  command->add_option("--kn", options->linear_normal_stiffness,
                      "K_N of the linear law [N/m] (default: backbone mean of the Hertz K_N)");
  command->add_option("--solver", options->moduli.method,
                      "auto (CHOLMOD where it fits, else multigrid), direct (CHOLMOD on rank 0), multigrid (block CG "
                      "with rigid-body MueLu, distributed) or iterative (Belos as the XML file sets it)")
      ->check(CLI::IsMember({"auto", "direct", "iterative", "multigrid"}))
      ->capture_default_str();
  command->add_option("--solver-params", options->moduli.parameter_file,
                      "Teuchos XML ParameterList merged over the defaults (docs/solvers.md)");
  command->add_option("--export-matrices", options->moduli.export_directory,
                      "Write G, Kloc and K (MatrixMarket) and dofs.txt into this directory");
  command->add_flag("--json", options->json, "Print one JSON object instead of a report");
  command->callback([options, &mpi] { run_moduli(*options, mpi); });
}

}  // namespace granet::apps
