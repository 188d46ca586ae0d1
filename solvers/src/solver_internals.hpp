#pragma once
// Private to solvers/: constructors of the concrete solvers and shared helpers.
#include <memory>

#include "granet/solvers/linear_solver.hpp"

namespace granet::solvers {

std::unique_ptr<LinearSolver> make_direct_solver(const Teuchos::RCP<const tpetra::CrsMatrix>& matrix,
                                                 const Teuchos::ParameterList& parameters);
std::unique_ptr<LinearSolver> make_iterative_solver(const Teuchos::RCP<const tpetra::CrsMatrix>& matrix,
                                                    const Teuchos::ParameterList& parameters);

/// A MueLu hierarchy for `matrix` (muelu_preconditioner.cpp, its own translation unit: MueLu's
/// headers are the heaviest), applied to blocks of any width; `levels`, if not null, receives
/// the hierarchy's number of levels. Collective.
Teuchos::RCP<Tpetra::Operator<double>> make_muelu_preconditioner(const Teuchos::RCP<const tpetra::CrsMatrix>& matrix,
                                                                  Teuchos::ParameterList& parameters, int* levels = nullptr);

namespace detail {
/// max_j ||r_j|| / max_j ||b_j||.
double residual_ratio(const tpetra::MultiVector& r, const tpetra::MultiVector& b);
}  // namespace detail

}  // namespace granet::solvers
