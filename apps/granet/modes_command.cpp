#include "modes_command.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/solvers/mode_file.hpp"
#include "granet/solvers/network_modes.hpp"
#include "command_forms.hpp"
#include "json_output.hpp"
#include "mode_options.hpp"
#include "option_checks.hpp"
#include "packing_options.hpp"
#include "provenance.hpp"
#include "state_checks.hpp"
#include "writable_outputs.hpp"

namespace granet::apps {
namespace {

struct ModesCommandOptions {
  PackingOptions packing;
  ModeCommandOptions common;
  int nev = 20;
  bool nev_given = false;
  std::string window;
  bool stiffness = false;
  int dos_bins = 0;
  std::string dos_method = "auto";
  double dos_max = 0.0;
  int kpm_moments = 300, kpm_vectors = 16;
  std::string csv_path, modes_path;
  bool json = false;
};

std::pair<double, double> parse_window(const std::string& text) {
  const auto colon = text.find(':');
  GRANET_REQUIRE(colon != std::string::npos, "--window: expected wmin:wmax, got '" + text + "'");
  try {
    std::size_t used_low = 0, used_high = 0;
    const double low = std::stod(text.substr(0, colon), &used_low), high = std::stod(text.substr(colon + 1), &used_high);
    GRANET_REQUIRE(used_low == colon && used_high == text.size() - colon - 1, "--window: trailing characters in '" + text + "'");
    return {low, high};
  } catch (const std::logic_error&) {
    throw InputError("--window: expected two numbers wmin:wmax, got '" + text + "'");
  }
}

struct DensityOfStates {
  std::string method;  ///< "exact" or "kpm"
  std::vector<double> edges, counts;
};

DensityOfStates density_of_states(const solvers::NetworkModes& a, const ModesCommandOptions& options) {
  DensityOfStates dos;
  const bool full = !a.spectrum.spectrum.empty() && options.window.empty();
  GRANET_REQUIRE(full || options.dos_method != "exact",
                 "--dos-method exact: needs the whole spectrum (--method dense, no --window)");
  const bool exact = full && options.dos_method != "kpm";
  double top = options.dos_max;
  if (!(top > 0.0))
    top = exact && !a.spectrum.modes.empty() ? a.spectrum.modes.back().angular_frequency * (1.0 + 1e-9)
                                             : std::sqrt(a.system.norm_bound);
  for (int k = 0; k <= options.dos_bins; ++k) dos.edges.push_back(top * k / options.dos_bins);
  if (exact) {
    dos.method = "exact";
    dos.counts = solvers::frequency_histogram(a.spectrum.modes, dos.edges);
  } else {
    dos.method = "kpm";
    solvers::KpmOptions kpm;
    kpm.moments = options.kpm_moments;
    kpm.vectors = options.kpm_vectors;
    dos.counts = solvers::kpm_histogram(a.system, a.kernel, dos.edges, kpm);
  }
  return dos;
}

nlohmann::json to_json(const solvers::NetworkModes& a, const std::optional<DensityOfStates>& dos) {
  const auto& s = a.spectrum;
  const auto& f = a.floppy;
  nlohmann::json omega = nlohmann::json::array(), lambda = nlohmann::json::array(), participation = nlohmann::json::array(),
                 rotational = nlohmann::json::array(), residual = nlohmann::json::array();
  for (const auto& m : s.modes) {
    omega.push_back(m.angular_frequency);
    lambda.push_back(m.eigenvalue);
    participation.push_back(m.participation);
    rotational.push_back(m.rotational_share);
    residual.push_back(m.residual);
  }
  nlohmann::json out = {
      {"omega", omega},
      {"eigenvalue", lambda},
      {"participation", participation},
      {"rotational_share", rotational},
      {"residual", residual},
      {"zero_modes", s.total_zero_modes()},
      {"zero_mode_kinds",
       {{"springless", f.springless_modes},
        {"translations", f.translations},
        {"one_contact", f.one_contact_modes},
        {"two_contact", f.two_contact_modes},
        {"other_local", f.other_local_modes},
        {"mechanisms", f.mechanisms}}},
      {"kernel_complete", s.kernel_complete},
      {"method", s.method},
      {"method_reason", s.method_reason},
      {"shift_invert_solver", s.shift_invert_solver},
      {"preconditioner", s.preconditioner},
      {"operator_applications", s.operator_applications},
      {"operator_setup_seconds", s.operator_setup_seconds},
      {"operator_seconds", s.operator_seconds},
      {"problem", s.problem},
      {"springs", f.springs},
      {"frictionless", f.frictionless},
      {"n_grains", a.system.n_grains},
      {"n_network_grains", a.system.dofs.n_nodes()},
      {"n_unknowns", a.system.n_unknowns()},
      {"norm_bound", s.norm_bound},
      {"max_residual", s.max_residual},
      {"ranks", a.ranks},
      {"seconds", s.seconds + a.assembly_seconds},
      {"eigensolver_runs", s.solves},
  };
  if (dos) {
    const double total = std::accumulate(dos->counts.begin(), dos->counts.end(), 0.0);
    nlohmann::json density = nlohmann::json::array();
    for (std::size_t k = 0; k < dos->counts.size(); ++k)
      density.push_back(total > 0 ? dos->counts[k] / (total * (dos->edges[k + 1] - dos->edges[k])) : 0.0);
    out["dos"] = {{"method", dos->method}, {"edges", dos->edges}, {"counts", dos->counts}, {"density", density}};
  }
  return out;
}

void print_report(const std::string& path, const solvers::NetworkModes& a, const std::optional<DensityOfStates>& dos) {
  const auto& s = a.spectrum;
  const auto& f = a.floppy;
  std::printf("%s: %s, springs %s%s\n", path.c_str(),
              s.problem == "mass" ? "vibration modes K~ v = omega^2 M v" : "stiffness spectrum K~ v = lambda v",
              f.springs.c_str(), f.frictionless ? ", normal springs only" : "");
  std::printf("  grains %zu (%zu in K~), contacts %zu, unknowns %zu\n", a.system.n_grains, a.system.dofs.n_nodes(),
              f.contacts, a.system.n_unknowns());
  std::printf("  zero modes %zu%s: springless grains %zu, translations %zu, one-contact %zu, two-contact %zu, "
              "other local %zu, mechanisms %zu\n",
              s.total_zero_modes(), s.kernel_complete ? "" : " (at least)", f.springless_modes, f.translations,
              f.one_contact_modes, f.two_contact_modes, f.other_local_modes, f.mechanisms);
  std::printf("  method %s on %d rank(s): %zu modes, max residual %.2e, %.3f s\n", s.method.c_str(), a.ranks,
              s.modes.size(), s.max_residual, s.seconds + a.assembly_seconds);
  const char* unit = s.problem == "mass" ? "omega [rad/s]" : "sqrt(lambda)";
  std::printf("  %6s %16s %14s %16s\n", "mode", unit, "participation", "rotational share");
  const std::size_t shown = std::min<std::size_t>(s.modes.size(), 20);
  for (std::size_t k = 0; k < shown; ++k)
    std::printf("  %6zu %16.8e %14.6f %16.6f\n", k + 1, s.modes[k].angular_frequency, s.modes[k].participation,
                s.modes[k].rotational_share);
  if (shown < s.modes.size()) std::printf("  ... %zu more (--json or --csv for all)\n", s.modes.size() - shown);
  if (dos) {
    std::printf("  density of states (%s): bin [%s], count\n", dos->method.c_str(), unit);
    for (std::size_t k = 0; k < dos->counts.size(); ++k)
      std::printf("    %14.6e %14.6e %12.3f\n", dos->edges[k], dos->edges[k + 1], dos->counts[k]);
  }
}

void write_csv(const std::string& path, const solvers::ModeSpectrum& s) {
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary);
    GRANET_CHECK_IO(out, temporary + ": cannot open for writing");
    out << "mode,omega,eigenvalue,participation,rotational_share,residual\n" << std::setprecision(17);
    for (std::size_t k = 0; k < s.modes.size(); ++k) {
      const auto& m = s.modes[k];
      out << k + 1 << ',' << m.angular_frequency << ',' << m.eigenvalue << ',' << m.participation << ','
          << m.rotational_share << ',' << m.residual << '\n';
    }
    GRANET_CHECK_IO(out.flush(), temporary + ": write failed");
  });
}

void write_modes(const std::string& path, const Packing& packing, const solvers::NetworkModes& a) {
  solvers::ModeFile file;
  const auto& s = a.spectrum;
  file.problem = s.problem;
  file.method = s.method;
  file.springs = a.floppy.springs;
  file.dofs_per_grain = a.system.dofs_per_grain();
  file.grain_id = packing.id;
  const std::size_t per = static_cast<std::size_t>(file.dofs_per_grain), grains = packing.n_grains();
  file.vectors.assign(s.modes.size() * grains * per, 0.0);
  for (std::size_t k = 0; k < s.modes.size(); ++k) {
    file.eigenvalue.push_back(s.modes[k].eigenvalue);
    file.omega.push_back(s.modes[k].angular_frequency);
    file.participation.push_back(s.modes[k].participation);
    file.rotational_share.push_back(s.modes[k].rotational_share);
    for (std::size_t node = 0; node < a.system.dofs.n_nodes(); ++node)
      for (std::size_t c = 0; c < per; ++c)
        file.vectors[(k * grains + a.system.dofs.grain_of_node[node]) * per + c] =
            s.vectors(static_cast<Eigen::Index>(node * per + c), static_cast<Eigen::Index>(k));
  }
  solvers::write_mode_file(path, file);
}

/// The report's JSON on rank 0 (null elsewhere); printed (as JSON or a report) if `print`.
nlohmann::json run_modes(ModesCommandOptions& options, bool root, const ReadResult* in_memory, bool print) {
  // Rank 0 writes the outputs, at the end: it checks them first, and the others hear of it.
  run_agreed([&] {
    if (root) require_writable_outputs({{"--modes", options.modes_path}, {"--csv", options.csv_path}});
  });
  const ReadResult read = options.packing.read(in_memory);
  const CheckedNetwork checked = checked_network(options.packing.path, read, options.packing.strict, root && print);
  const network::ContactNetwork& net = checked.network;
  solvers::ModesOptions modes = options.common.modes();
  modes.nev = options.nev;
  if (!options.window.empty()) modes.window = parse_window(options.window);
  GRANET_REQUIRE(options.dos_bins >= 0, "--dos: the number of bins must be positive");
  modes.keep_vectors = !options.modes_path.empty();
  solvers::NetworkModes a =
      solvers::analyse_network_modes(MPI_COMM_WORLD, read.packing, net, options.common.vibration(!options.stiffness), modes);
  // The dense path returns the whole spectrum; --nev asks for the lowest K of it.
  if (options.nev_given && !modes.window && a.spectrum.modes.size() > static_cast<std::size_t>(options.nev)) {
    a.spectrum.modes.resize(static_cast<std::size_t>(options.nev));
    if (a.spectrum.vectors.cols() > options.nev) a.spectrum.vectors.conservativeResize(Eigen::NoChange, options.nev);
  }
  std::optional<DensityOfStates> dos;
  if (options.dos_bins > 0) dos = density_of_states(a, options);
  if (!root) return nullptr;
  if (print)
    for (const std::string& note : read.notes) std::cerr << "note: " << options.packing.path << ": " << note << '\n';
  if (!options.csv_path.empty()) write_csv(options.csv_path, a.spectrum);
  if (!options.modes_path.empty()) write_modes(options.modes_path, read.packing, a);
  nlohmann::json out = to_json(a, dos);
  out["checks"] = checks_json(checked.checks);
  out["source"] = provenance_json(options.packing, read);
  out["settings"] = options.common.settings_json();
  if (print && options.json) {
    std::cout << out.dump(2) << std::endl;
  } else if (print) {
    print_report(options.packing.path, a, dos);
    std::printf("  source: %s\n", provenance_line(options.packing, read).c_str());
  }
  return out;
}

void declare_modes_options(CLI::App& command, ModesCommandOptions& options) {
  options.packing.declare(command);
  options.packing.declare_strict(command);
  options.common.declare(command);
  command.add_option("--nev", options.nev, "The lowest K non-zero modes (the dense path computes all)")
      ->check(positive_integer())
      ->capture_default_str()
      ->each([&options](const std::string&) { options.nev_given = true; });
  command.add_option("--window", options.window, "Only modes with omega in wmin:wmax [rad/s]");
  auto* mass = command.add_flag("--mass", "K~ v = omega^2 M v (the default)");
  auto* stiffness = command.add_flag("--stiffness", options.stiffness, "The plain stiffness spectrum K~ v = lambda v");
  mass->excludes(stiffness);
  command.add_option("--dos", options.dos_bins, "Density of states as a histogram of this many bins")->check(positive_integer());
  command.add_option("--dos-method", options.dos_method,
                     "exact (the whole spectrum, dense path), kpm (kernel polynomial estimate) or auto")
      ->check(CLI::IsMember({"auto", "exact", "kpm"}))
      ->capture_default_str();
  command.add_option("--dos-max", options.dos_max, "Upper edge of the histogram [rad/s] (default: the largest frequency, or sqrt(||A||))")
      ->check(positive_number());
  command.add_option("--kpm-moments", options.kpm_moments, "Chebyshev moments of the KPM estimate")
      ->check(positive_integer())
      ->capture_default_str();
  command.add_option("--kpm-vectors", options.kpm_vectors, "Random vectors of the KPM estimate")
      ->check(positive_integer())
      ->capture_default_str();
  command.add_option("--csv", options.csv_path, "Write omega, participation, rotational share per mode to this CSV file");
  command.add_option("--modes", options.modes_path, "Store the eigenvectors in this HDF5 file (docs/modes.md)");
  command.add_flag("--json", options.json, "Print one JSON object instead of a report");
}

}  // namespace

void register_modes_command(CLI::App& app, const MpiSession& mpi) {
  register_command(app, mpi, "modes", "Eigenmodes of the contact network: frequencies, participation, density of states",
                   declare_modes_options, run_modes);
}

nlohmann::json modes_json(const std::vector<std::string>& args, const ReadResult* in_memory) {
  return command_json("modes", args, in_memory, declare_modes_options, run_modes);
}

}  // namespace granet::apps
