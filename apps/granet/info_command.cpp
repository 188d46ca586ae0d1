#include "info_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"
#include "command_forms.hpp"
#include "json_output.hpp"
#include "packing_options.hpp"
#include "provenance.hpp"
#include "state_checks.hpp"

namespace granet::apps {
namespace {

struct InfoOptions {
  PackingOptions packing;
  bool json = false;
};

std::string number(double value, const char* format = "%.6g") {
  if (!std::isfinite(value)) return "undefined";
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string matrix_row(const Eigen::Matrix3d& m, int row, const char* format) {
  return "[" + number(m(row, 0), format) + ", " + number(m(row, 1), format) + ", " + number(m(row, 2), format) + "]";
}

void print_table(const std::string& path, const ReadResult& read, const network::StateSummary& s,
                 const std::vector<network::PhysicalCheck>& checks) {
  const Packing& p = read.packing;
  auto line = [](const std::string& label, const std::string& value) {
    std::printf("  %-34s %s\n", label.c_str(), value.c_str());
  };
  std::printf("%s (%s)\n", path.c_str(), format_name(read.format).c_str());
  line("grains N", std::to_string(s.n_grains));
  const Eigen::Vector3d w = p.cell.widths();
  line("cell widths [m]", number(w[0]) + " x " + number(w[1]) + " x " + number(w[2]) +
                              (p.cell.is_orthogonal() ? " (orthogonal)" : " (sheared)"));
  line("material E [Pa], nu, mu, rho", number(p.material.youngs_modulus) + ", " + number(p.material.poisson_ratio) +
                                           ", " + number(p.material.friction) + ", " + number(p.material.density));
  line("solid fraction Phi", number(s.solid_fraction));
  line("contacts: geometric / backbone Nc", std::to_string(s.n_geometric_contacts) + " / " + std::to_string(s.n_backbone_contacts));
  line("coordination z = 2Nc/N", number(s.coordination));
  line("rattlers: count, fraction x0", std::to_string(s.n_rattlers) + ", " + number(s.rattler_fraction));
  line("backbone coordination z*", number(s.backbone_coordination));
  for (int a = 0; a < 3; ++a) line(a == 0 ? "stress sigma [Pa]" : "", matrix_row(s.stress, a, "%.6g"));
  line("pressure P [Pa]", number(s.pressure));
  line("K0 = (s22 + s33) / (2 s11)", number(s.k0));
  line("K0 of the normal forces alone", number(s.k0_normal_forces));
  line("stiffness level kappa", number(s.stiffness_level));
  for (int a = 0; a < 3; ++a) line(a == 0 ? "fabric <n n>" : "", matrix_row(s.fabric, a, "%.5f"));
  line("fabric anisotropy c2", number(s.c2));
  line("force anisotropy f2", number(s.f2));
  line("K0 of eq. (13) from c2, f2", number(s.k0_first_order));
  line("mean normal force <F_N> [N]", number(s.mean_normal_force));
  line("mean overlap <h>/<D>", number(s.mean_overlap));
  line("force imbalance max|F|/<F_N>", number(s.force_imbalance));
  line("torque imbalance max|T|/(<F_N><D>)", number(s.torque_imbalance));
  line("kinetic energy per grain [J]", number(s.kinetic_energy_per_grain));
  line("kinetic ratio (per grain / per contact)", number(s.kinetic_ratio));
  if (s.n_stale_stored_contacts > 0) {
    line("stored contacts no longer touching", std::to_string(s.n_stale_stored_contacts) + " (ignored)");
  }
  line("physical checks", checks_line(checks));
}

/// --all-states: one row per state of the series (the rows on rank 0; the CSV table if `print`).
nlohmann::json run_info_all_states(const InfoOptions& options, bool root, bool print) {
  const std::size_t n = options.packing.count_states();
  nlohmann::json rows = nlohmann::json::array();
  if (root && print && !options.json)
    std::printf("index,label,sigma11,sigma22,sigma33,P,phi,z,z_star,x0,K0,c2,f2,force_imbalance,checks,K0_normal_forces,K0_first_order\n");
  for (std::size_t k = 0; k < n; ++k) {
    PackingOptions one = options.packing;
    one.state = static_cast<long>(k);
    const ReadResult read = one.read();
    const CheckedNetwork checked =
        checked_network(one.path + " state " + std::to_string(k), read, options.packing.strict, root && print);
    const network::StateSummary& s = checked.summary;
    if (!root) continue;
    const std::string& label = read.label;
    nlohmann::json row = to_json(s);
    row["index"] = k;
    row["label"] = label;
    row["checks"] = checks_json(checked.checks);
    rows.push_back(row);
    if (print && !options.json) {
      std::printf("%zu,\"%s\",%.10g,%.10g,%.10g,%.10g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.4g,%s,%.8g,%.8g\n", k,
                  label.c_str(), s.stress(0, 0), s.stress(1, 1), s.stress(2, 2), s.pressure, s.solid_fraction,
                  s.coordination, s.backbone_coordination, s.rattler_fraction, s.k0, s.c2, s.f2, s.force_imbalance,
                  checks_field(checked.checks).c_str(), s.k0_normal_forces, s.k0_first_order);
    }
  }
  if (root && print && options.json) std::cout << rows.dump(2) << std::endl;
  return root ? rows : nlohmann::json();
}

/// The report's JSON on rank 0 (null elsewhere); printed (as JSON or a table) if `print`.
nlohmann::json run_info(InfoOptions& options, bool root, const ReadResult* in_memory, bool print) {
  if (options.packing.all_states && !in_memory) return run_info_all_states(options, root, print);
  // Every rank reads and analyses the (small) state; rank 0 alone prints.
  const ReadResult read = options.packing.read(in_memory);
  const CheckedNetwork checked = checked_network(options.packing.path, read, options.packing.strict, root && print);
  if (!root) return nullptr;
  if (print)
    for (const std::string& note : read.notes) std::cerr << "note: " << options.packing.path << ": " << note << '\n';
  nlohmann::json out = to_json(checked.summary);
  out["checks"] = checks_json(checked.checks);
  out["source"] = provenance_json(options.packing, read);
  out["file"] = options.packing.path;
  out["format"] = format_name(read.format);
  out["cell"] = to_json(Eigen::Matrix3d(read.packing.cell.h().transpose()));
  const Material& m = read.packing.material;
  out["material"] = {{"E", m.youngs_modulus}, {"nu", m.poisson_ratio}, {"mu", m.friction}, {"density", m.density}};
  out["notes"] = read.notes;
  if (print && options.json) std::cout << out.dump(2) << std::endl;
  if (print && !options.json) print_table(options.packing.path, read, checked.summary, checked.checks);
  return out;
}

void declare_info_options(CLI::App& command, InfoOptions& options) {
  options.packing.declare(command);
  options.packing.declare_all_states(command);
  options.packing.declare_strict(command);
  command.add_flag("--json", options.json, "Print one JSON object instead of a table");
}

}  // namespace

void register_info_command(CLI::App& app, const MpiSession& mpi) {
  register_command(app, mpi, "info", "Describe a packing: density, coordination, stress, fabric, equilibrium",
                   declare_info_options, run_info);
}

nlohmann::json info_json(const std::vector<std::string>& args, const ReadResult* in_memory) {
  return command_json("info", args, in_memory, declare_info_options, run_info);
}

}  // namespace granet::apps
