// compute_modes(): the method chosen, then the dense path (dense_modes.cpp) or the Krylov
// search (krylov_mode_search.cpp); the mode metrics are in mode_metrics.cpp.
#include "granet/solvers/vibration_modes.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_Map.hpp>

#include <algorithm>
#include <chrono>

#include "eigen_internals.hpp"
#include "granet/core/error.hpp"
#include "granet/solvers/linear_solver.hpp"
#include "granet/solvers/solver_choice.hpp"
#include "krylov_mode_search.hpp"

namespace granet::solvers {

EigenMethod parse_eigen_method(const std::string& name) {
  if (name == "auto") return EigenMethod::automatic;
  if (name == "dense") return EigenMethod::dense;
  if (name == "lobpcg") return EigenMethod::lobpcg;
  if (name == "block-davidson") return EigenMethod::block_davidson;
  if (name == "krylov-schur") return EigenMethod::krylov_schur;
  if (name == "lobpcg-multigrid") return EigenMethod::lobpcg_multigrid;
  throw InputError("eigensolver: unknown name '" + name +
                   "' (expected auto, dense, lobpcg, block-davidson, krylov-schur or lobpcg-multigrid)");
}

std::string eigen_method_name(EigenMethod method) {
  switch (method) {
    case EigenMethod::automatic: return "auto";
    case EigenMethod::dense: return "dense";
    case EigenMethod::lobpcg: return "lobpcg";
    case EigenMethod::block_davidson: return "block-davidson";
    case EigenMethod::krylov_schur: return "krylov-schur";
    case EigenMethod::lobpcg_multigrid: return "lobpcg-multigrid";
  }
  return "?";
}

ModeSpectrum compute_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel,
                           const ModesOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  GRANET_REQUIRE(options.nev > 0, "number of modes: must be positive");
  if (options.window)
    GRANET_REQUIRE(options.window->first >= 0.0 && options.window->second > options.window->first,
                   "frequency window: needs 0 <= wmin < wmax");
  GRANET_REQUIRE(options.factorization == "cholmod" || options.factorization == "mumps",
                 "modes: the factorization must be cholmod or mumps, got '" + options.factorization + "'");
  // Read (and its keys checked) whatever the method, so that a wrong file is never silently
  // ignored; MueLu checks its own sublist when lobpcg-multigrid builds the hierarchy.
  const Teuchos::ParameterList parameters = merged_solver_parameters(
      read_solver_parameter_file(options.parameter_file, *system.map->getComm()), options.parameter_file);
  ModeSpectrum out;
  out.structural_zero_modes = kernel.in_matrix();
  out.springless_zero_modes = kernel.springless_modes();
  out.norm_bound = system.norm_bound;
  out.problem = system.options.mass_weighted ? "mass" : "stiffness";
  EigenMethod method = options.method;
  out.method_reason = "requested";
  if (method == EigenMethod::automatic) {
    // Rank 0's memory decides, the same choice on every rank.
    double available = available_memory_bytes();
    Teuchos::broadcast<int, double>(*system.map->getComm(), 0, 1, &available);
    // The model counts grains of 6 unknowns (K~'s): a frictionless network's 3 count for half.
    const SolverChoice choice =
        choose_modes_method(system.n_unknowns(), (system.n_unknowns() + 5) / 6, options.dense_limit, available);
    method = parse_eigen_method(choice.solver);
    out.method_reason = choice.reason;
    if (options.window && method == EigenMethod::lobpcg_multigrid) {
      method = EigenMethod::krylov_schur;
      out.method_reason += "; a window needs the factorization: krylov-schur";
    }
  }
  // A window needs (A - sigma I)^-1, which only a factorization gives.
  GRANET_REQUIRE(!(options.window && method == EigenMethod::lobpcg_multigrid),
                 "modes: lobpcg-multigrid finds the lowest modes only; a frequency window needs a factorization "
                 "(--method krylov-schur)");
  if (options.window && method != EigenMethod::dense && method != EigenMethod::krylov_schur) {
    method = EigenMethod::krylov_schur;
    out.method_reason += "; a window is searched by krylov-schur";
  }
  out.method = eigen_method_name(method);
  if (system.n_unknowns() == 0) {
    out.kernel_complete = true;
  } else if (method == EigenMethod::dense) {
    detail::dense_modes(system, kernel, options, out);
  } else {
    detail::krylov_modes(system, kernel, method, options, parameters.sublist("Multigrid"), out);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::vector<double> frequency_histogram(const std::vector<Mode>& modes, const std::vector<double>& edges) {
  std::vector<double> counts(edges.size() > 1 ? edges.size() - 1 : 0, 0.0);
  for (const Mode& m : modes) {
    const auto it = std::upper_bound(edges.begin(), edges.end(), m.angular_frequency);
    if (it == edges.begin() || it == edges.end()) continue;
    counts[static_cast<std::size_t>(it - edges.begin() - 1)] += 1.0;
  }
  return counts;
}

}  // namespace granet::solvers
