#pragma once
// `--solver auto` of the moduli: CHOLMOD on rank 0 for small networks where its factor fits in
// memory, the multigrid-preconditioned block CG beyond; `--method auto` of the modes likewise
// (dense, the factored shift and invert, or LOBPCG preconditioned by multigrid). Trilinos-free.
#include <cstddef>
#include <string>

namespace granet::solvers {

struct SolverChoice {
  std::string solver;                   ///< "direct" or "multigrid"; the modes: the method's name
  std::string reason;                   ///< one line, printed with the result
  double estimated_direct_bytes = 0.0;  ///< the model's peak memory of the direct solve
  double available_bytes = 0.0;         ///< what the machine of rank 0 has
};

/// Peak memory of the direct solve (gather, CHOLMOD factor, refinement) for `backbone_grains`:
/// nested-dissection fill grows like N^1.4 in 3D; the constant is the measured peak at 4000
/// grains (docs/benchmarks.md).
double estimated_direct_bytes(std::size_t backbone_grains);

/// MemAvailable of /proc/meminfo [bytes]; 0 if it cannot be read.
double available_memory_bytes();

/// Direct below 20 000 backbone grains while its estimated memory stays below half of
/// `available_bytes`, multigrid otherwise.
SolverChoice choose_solver(std::size_t backbone_grains, double available_bytes);

/// `granet modes --method auto`: "dense" up to `dense_limit` unknowns; above, "krylov-schur"
/// (shift and invert, CHOLMOD on rank 0: the quicker, 1.5x at 10^5 grains) while the factor's
/// estimated memory (that of the direct solve of `network_grains`, 6 unknowns each) stays below
/// half of `available_bytes` (0: unknown, krylov-schur), "lobpcg-multigrid" (no factorization)
/// beyond. `solver` holds the method.
SolverChoice choose_modes_method(std::size_t unknowns, std::size_t network_grains, std::size_t dense_limit,
                                 double available_bytes);

}  // namespace granet::solvers
