#include "moduli_analysis.hpp"

#include <mpi.h>

#include "granet/network/contact_network.hpp"
#include "json_output.hpp"
#include "state_checks.hpp"

namespace granet::apps {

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

nlohmann::json law_json(const AnalysisOptions& options, const solvers::ModuliReport& report) {
  nlohmann::json law = {{"name", options.law}, {"solver", report.solver_choice},
                        {"solver_parameters", options.moduli.parameter_file}};
  if (options.linear_normal_stiffness) law["K_N"] = *options.linear_normal_stiffness;
  return law;
}

NetworkHeld network_held(const AnalysisOptions& options) {
  return options.moduli.export_directory.empty() ? NetworkHeld::part : NetworkHeld::whole;
}

Analysis analyse(const std::string& path, const ReadResult& read, AnalysisOptions& options, bool strict, bool warn,
                 network::ContactNetwork* built) {
  CheckedNetwork checked = checked_network(path, read, strict, warn, network_held(options), built);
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

}  // namespace granet::apps
