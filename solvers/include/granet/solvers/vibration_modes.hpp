#pragma once
// Eigenmodes of the contact network: A y = lambda y with A = S^-1 K~ S^-1 (network/
// vibration_system.hpp), so lambda = omega^2 of K~ v = omega^2 M v when mass-weighted. Zero
// modes (the structural kernel, mechanisms, springless grains) are counted apart from the
// spectrum.
// Methods (docs/modes.md):
//   dense         the whole spectrum by LAPACK dsyevd on rank 0; the reference;
//   lobpcg, block-davidson, krylov-schur
//                 Anasazi on (A + s I)^-1 (shift-and-invert, s = 1e-8 of ||A||, factored by
//                 CHOLMOD on rank 0, or by MUMPS over every rank), orthogonal to the structural
//                 kernel, for the lowest modes; a frequency window uses Krylov-Schur on
//                 (A - sigma I)^-1 (KLU2 on rank 0, or MUMPS with pivoting);
//   lobpcg-multigrid
//                 Anasazi LOBPCG on A itself, orthogonal to the structural kernel,
//                 preconditioned by one V-cycle of the moduli's multigrid hierarchy on A + sI:
//                 no factorization, everything distributed; the lowest modes only.
// Every returned mode is checked: lambda is its Rayleigh quotient and its residual
// ||A y - lambda y|| / ||A|| is reported.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "granet/network/structural_kernel.hpp"
#include "granet/network/vibration_system.hpp"

namespace granet::solvers {

enum class EigenMethod { automatic, dense, lobpcg, block_davidson, krylov_schur, lobpcg_multigrid };

/// "auto", "dense", "lobpcg", "block-davidson", "krylov-schur" or "lobpcg-multigrid"; throws
/// InputError otherwise.
EigenMethod parse_eigen_method(const std::string& name);
std::string eigen_method_name(EigenMethod method);

struct ModesOptions {
  EigenMethod method = EigenMethod::automatic;
  /// `automatic` takes the dense path up to this many unknowns, above Krylov-Schur while the
  /// factor fits in half of rank 0's available memory, lobpcg-multigrid beyond
  /// (choose_modes_method, solver_choice.hpp).
  std::size_t dense_limit = 4000;
  /// The lowest non-zero modes wanted (ignored with a window; the dense path returns all).
  int nev = 20;
  /// Modes with sqrt(lambda) (omega, rad/s, when mass-weighted) in [first, second].
  std::optional<std::pair<double, double>> window;
  /// Anasazi's convergence tolerance. Shift and invert: the residual relative to the eigenvalue
  /// of the inverted operator (the Rayleigh quotients returned are accurate to about its
  /// square); lobpcg-multigrid: the residual ||A y - lambda y|| / (||A|| |y|) itself.
  double tolerance = 1e-9;
  int block_size = 0;         ///< 0: the method's default (1 Krylov-Schur, 4 Block Davidson, 10 LOBPCG), at most nev
  int max_restarts = 500;
  /// lambda <= zero_threshold * ||A|| counts as a zero mode.
  double zero_threshold = 1e-10;
  /// Keep the eigenvectors (rank 0), and the mechanism vectors.
  bool keep_vectors = false;
  /// Of the shift-and-invert: "cholmod" (on rank 0; KLU2 for a window's indefinite A - sigma I)
  /// or "mumps" (distributed over every rank; with pivoting for a window).
  std::string factorization = "cholmod";
  /// lobpcg-multigrid: a Teuchos XML parameter list (docs/solvers.md) whose "Multigrid" sublist
  /// ("MueLu", "Block Scaling") sets up the preconditioner; empty for the defaults.
  std::string parameter_file;
};

struct Mode {
  double eigenvalue = 0.0;        ///< lambda = omega^2 [rad^2/s^2] (plain stiffness: K~ units)
  double angular_frequency = 0.0; ///< omega = sqrt(lambda) [rad/s] (plain stiffness: sqrt of K~ units)
  double participation = 0.0;     ///< (sum_g a_g)^2 / (N sum_g a_g^2), a_g = |y_g|^2, N all grains
  double rotational_share = 0.0;  ///< share of |y|^2 in rotations: of the kinetic energy
  double residual = 0.0;          ///< ||A y - lambda y|| / (||A|| |y|)
};

struct ModeSpectrum {
  std::vector<Mode> modes;               ///< non-zero modes, ascending
  std::vector<double> spectrum;          ///< dense path: every eigenvalue of A, ascending
  std::size_t structural_zero_modes = 0; ///< in A: translations and local modes
  std::size_t numerical_zero_modes = 0;  ///< in A: eigenvalues below the threshold, structural included
  std::size_t springless_zero_modes = 0; ///< of the grains without a spring, outside A
  bool kernel_complete = false;  ///< the count of zero modes is exhaustive (dense, or a non-zero mode was reached)
  std::string method;
  std::string method_reason;             ///< why `auto` chose it (else "requested")
  std::string problem;                   ///< "mass" or "stiffness"
  double norm_bound = 0.0;               ///< ||A|| bound used for thresholds
  double max_residual = 0.0;
  double seconds = 0.0;
  int solves = 0;                        ///< eigensolver runs (the lowest-mode search may enlarge nev)
  std::string shift_invert_solver;       ///< Anasazi: the factorization's solver name (empty: dense path, lobpcg-multigrid)
  std::string preconditioner;            ///< lobpcg-multigrid: the preconditioner's name (else empty)
  long long operator_applications = 0;   ///< Anasazi: vectors the shifted inverse (or the preconditioner) was applied to
  long long refinement_steps = 0;        ///< ... and the direct solver's refinement steps for them
  /// The factorization's seconds and its solves' (lobpcg-multigrid: the preconditioner's set-up
  /// and its applications).
  double operator_setup_seconds = 0.0, operator_seconds = 0.0;
  /// Rank 0, with keep_vectors: eigenvectors v = S^-1 y of the modes (n_unknowns x modes),
  /// normalised to v^T M v = 1 (plain: |v| = 1), rows in the order of system.dofs.
  Eigen::MatrixXd vectors;
  /// Rank 0: an orthonormal basis (y coordinates) of the zero modes not in the structural kernel.
  Eigen::MatrixXd mechanisms;
  std::size_t total_zero_modes() const { return numerical_zero_modes + springless_zero_modes; }
};

/// Collective.
ModeSpectrum compute_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel,
                           const ModesOptions& options);

/// Counts per bin of the non-zero frequencies in [edges[k], edges[k+1]).
std::vector<double> frequency_histogram(const std::vector<Mode>& modes, const std::vector<double>& edges);

/// The density of states of A by the kernel polynomial method (Chebyshev moments with the
/// Jackson kernel, traces estimated with Rademacher vectors projected off the structural
/// kernel), integrated over each frequency bin: the expected number of eigenvalues with
/// sqrt(lambda) in [edges[k], edges[k+1]). Collective; deterministic for a given seed.
struct KpmOptions {
  int moments = 300;
  int vectors = 16;
  unsigned seed = 1;
};
std::vector<double> kpm_histogram(const network::VibrationSystem& system, const network::StructuralKernel& kernel,
                                  const std::vector<double>& edges, const KpmOptions& options = {});

}  // namespace granet::solvers
