#pragma once
// The moduli of seed eq. (10): C = (k - L K~^{-1} L^T) / Omega, six right-hand sides, one
// factorization; and the stress-imposed route (eq. 6 with unit stress increments), which gives
// the compliance C^{-1} and serves as a cross-check.
#include <Teuchos_ParameterList.hpp>

#include "granet/network/elastic_system.hpp"
#include "granet/solvers/linear_solver.hpp"

namespace granet::solvers {

struct SchurComplement {
  Matrix6 moduli = Matrix6::Zero();  ///< C [Pa], Voigt, engineering shear
  Matrix6 voigt = Matrix6::Zero();      ///< C^V = k / Omega
  double symmetry_error = 0.0;          ///< ||C - C^T||_F / ||C||_F
  SolveReport report;
};

/// Solves K~ X = L^T with `solver` (built for system.k_tilde) and forms C. Throws
/// NumericalError if the residual exceeds `residual_tolerance`.
SchurComplement schur_complement(const network::ElasticSystem& system, LinearSolver& solver,
                                 double residual_tolerance);

/// Convenience: builds the solver from `parameters` (defaults: default_solver_parameters()).
SchurComplement schur_complement(const network::ElasticSystem& system, const Teuchos::ParameterList& parameters);

/// The full K (grains and the six strains) with the imposed loads (0, Omega e_a): returns the
/// six strain responses as the columns of the compliance S = C^{-1} [1/Pa]. Needs a grounded
/// system. Throws NumericalError if a residual exceeds the tolerance of `parameters`.
Matrix6 compliance_by_stress_route(const network::ElasticSystem& system,
                                            const Teuchos::ParameterList& parameters);

}  // namespace granet::solvers
