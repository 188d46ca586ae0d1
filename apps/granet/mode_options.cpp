#include "mode_options.hpp"

#include "option_checks.hpp"

namespace granet::apps {

void ModeCommandOptions::declare(CLI::App& command) {
  command.add_option("--springs", springs,
                     "Contacts that act as springs: backbone (force-carrying, as for the moduli) or all (every overlap)")
      ->check(CLI::IsMember({"backbone", "all"}))
      ->capture_default_str();
  command.add_flag("--frictionless", frictionless, "Normal springs only (K_T = 0); 3 unknowns (translations) per grain");
  command.add_option("--law", law, "Contact law: hertz or linear (one K_N for all)")
      ->check(CLI::IsMember({"hertz", "linear"}))
      ->capture_default_str();
  command.add_option("--method", method,
                     "Eigensolver: auto, dense, lobpcg, block-davidson, krylov-schur (these three by shift and invert) or "
                     "lobpcg-multigrid (no factorization: LOBPCG on A preconditioned by multigrid)")
      ->check(CLI::IsMember({"auto", "dense", "lobpcg", "block-davidson", "krylov-schur", "lobpcg-multigrid"}))
      ->capture_default_str();
  command.add_option("--dense-limit", dense_limit, "auto: dense at or below this many unknowns")->capture_default_str();
  command.add_option("--tolerance", tolerance,
                     "Anasazi convergence tolerance (lobpcg-multigrid: the residual |Ay - lambda y| / (|A| |y|))")->check(positive_number())->capture_default_str();
  command.add_option("--zero-threshold", zero_threshold, "A mode with lambda <= this x ||A|| is a zero mode")
      ->check(positive_number())
      ->capture_default_str();
  command.add_option("--max-restarts", max_restarts, "Anasazi restarts before giving up (LOBPCG: 50 iterations each)")->check(positive_integer())->capture_default_str();
  command.add_option("--block-size", block_size, "Anasazi block size (default: 1 Krylov-Schur, 4 Block Davidson, 10 LOBPCG)")
      ->check(positive_integer());
  command.add_option("--factorization", factorization,
                     "Shift-and-invert of the Anasazi methods: cholmod (on rank 0; KLU2 in a window) or mumps "
                     "(distributed over every rank)")
      ->check(CLI::IsMember({"cholmod", "mumps"}))
      ->capture_default_str();
  command.add_option("--solver-params", parameter_file,
                     "Teuchos XML solver parameters (docs/solvers.md): lobpcg-multigrid sets up its preconditioner "
                     "from their Multigrid sublist");
}

network::VibrationOptions ModeCommandOptions::vibration(bool mass_weighted) const {
  network::VibrationOptions v;
  v.springs = network::parse_spring_set(springs);
  v.frictionless = frictionless;
  v.mass_weighted = mass_weighted;
  v.contact_law.law = network::parse_contact_law(law);
  return v;
}

solvers::ModesOptions ModeCommandOptions::modes() const {
  solvers::ModesOptions m;
  m.method = solvers::parse_eigen_method(method);
  m.dense_limit = dense_limit;
  m.tolerance = tolerance;
  m.zero_threshold = zero_threshold;
  m.max_restarts = max_restarts;
  m.block_size = block_size;
  m.factorization = factorization;
  m.parameter_file = parameter_file;
  return m;
}

nlohmann::json ModeCommandOptions::settings_json() const {
  return {{"springs", springs},   {"frictionless", frictionless},     {"contact_law", law},
          {"method", method},     {"dense_limit", dense_limit},       {"tolerance", tolerance},
          {"zero_threshold", zero_threshold}, {"max_restarts", max_restarts}, {"block_size", block_size},
          {"factorization", factorization}, {"solver_params", parameter_file}};
}

}  // namespace granet::apps
