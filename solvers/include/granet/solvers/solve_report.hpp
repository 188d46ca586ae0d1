#pragma once
#include <string>

namespace granet::solvers {

/// What a linear solve did and how well: every solve reports its own residual.
struct SolveReport {
  std::string name;            ///< e.g. "direct:cholmod", "iterative:Pseudo Block CG+ifpack2:RELAXATION"
  double residual = 0.0;       ///< max_j ||K~ x_j - b_j|| / max_j ||b_j||
  int iterations = 0;          ///< refinement steps (direct) or Krylov iterations (iterative)
  double setup_seconds = 0.0;  ///< factorization or preconditioner set-up
  double solve_seconds = 0.0;
};

}  // namespace granet::solvers
