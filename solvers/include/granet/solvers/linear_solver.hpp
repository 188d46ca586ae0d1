#pragma once
// Solvers of K~ X = B for the distributed, symmetric positive semi-definite K~ (its kernel holds
// the floppy modes; right-hand sides of the moduli problem are orthogonal to it). Created from
// a Teuchos::ParameterList (docs/solvers.md lists the parameters); every solve measures its own
// residual, and the caller checks it.
#include <memory>
#include <string>

#include "granet/network/tpetra_types.hpp"
#include "granet/solvers/solve_report.hpp"

namespace Teuchos {
class ParameterList;
}

namespace granet::solvers {

class LinearSolver {
public:
  virtual ~LinearSolver() = default;
  /// Solves for all columns of b at once; x is overwritten.
  virtual SolveReport solve(const tpetra::MultiVector& b, tpetra::MultiVector& x) = 0;
};

/// The default parameters (docs/solvers.md).
Teuchos::ParameterList default_solver_parameters();

/// The defaults with `given` merged over them. Every key of `given` must be one of the
/// defaults', at the same place and of the same type, else InputError naming it and the valid
/// keys; the sublists handed to a Trilinos package (Iterative/Ifpack2, MueLu, Belos) are the
/// package's to check.
Teuchos::ParameterList merged_solver_parameters(const Teuchos::ParameterList& given);

/// The parameter list of a Teuchos XML file, read on rank 0, its text broadcast and parsed on
/// every rank (empty for an empty path); InputError naming the file, on every rank, if it is
/// missing or not a parameter list. Collective.
Teuchos::ParameterList read_solver_parameter_file(const std::string& path, const tpetra::Comm& comm);

/// merged_solver_parameters(given), its errors naming `source` (the file `given` was read from).
Teuchos::ParameterList merged_solver_parameters(const Teuchos::ParameterList& given, const std::string& source);

/// `parameters` "Solver" = "direct" or "iterative" and the matching sublist. Collective.
std::unique_ptr<LinearSolver> make_linear_solver(const Teuchos::RCP<const tpetra::CrsMatrix>& matrix,
                                                 const Teuchos::ParameterList& parameters);

/// max_j ||A x_j - b_j|| / max_j ||b_j||.
double relative_residual(const tpetra::CrsMatrix& matrix, const tpetra::MultiVector& x, const tpetra::MultiVector& b);

}  // namespace granet::solvers
