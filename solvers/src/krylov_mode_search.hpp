#pragma once
// Private to solvers/: the iterative path of compute_modes(). Anasazi on the shift-and-invert
// operator, or LOBPCG on A preconditioned by multigrid (eigen_internals.hpp), orthogonal to the
// structural kernel, run as often as the
// restart policy asks: a run that falls short looks for the rest only, every pair found so far
// joining the structural kernel as an auxiliary vector, so no work is repeated.
#include <cstddef>
#include <vector>

#include "granet/solvers/vibration_modes.hpp"

namespace Teuchos {
class ParameterList;
}

namespace granet::solvers::detail {

/// How many pairs each run asks for, and when the search is done.
///   lowest modes  ask for nev + 5; after a run, for what is missing (+ 5), and for twice the
///                 last request while runs meet only mechanisms (zero modes), until nev
///                 non-zero modes are found;
///   a window      (A - sigma I)^-1 with sigma in the middle of [wmin^2, wmax^2]: ask for 20,
///                 then twice the last request, until a run reaches past the window's edge.
/// Always: at most 11 runs, a request of at most a third of the space not yet explored (room
/// for the Krylov basis), and a stop when fewer than 4 dimensions are left.
class RestartPolicy {
public:
  /// `room`: the dimension outside the structural kernel.
  RestartPolicy(const ModesOptions& options, double norm_bound, std::size_t room);

  double shift() const { return shift_; }
  /// A - shift I is positive definite (the lowest-mode search) and can be factored by Cholesky.
  bool definite() const { return !options_.window.has_value(); }
  int next_nev() const;
  /// Takes the eigenvalues one run found; returns true when the search is done.
  bool record(const std::vector<double>& eigenvalues);
  /// Every zero mode has been seen (a non-zero mode was reached, or a window from 0 covered).
  bool kernel_complete() const { return kernel_complete_; }

private:
  const ModesOptions& options_;
  double zero_, shift_ = 0.0, reach_ = 0.0;
  std::size_t room_;
  int wanted_, runs_ = 0;
  std::size_t wanted_found_ = 0;
  double farthest_ = 0.0;
  bool kernel_complete_ = false;
};

/// Collective. Fills `out`'s modes, zero-mode count, mechanisms, vectors and statistics.
/// `multigrid`: the solver parameters' "Multigrid" sublist, for lobpcg-multigrid's preconditioner.
void krylov_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel, EigenMethod method,
                  const ModesOptions& options, const Teuchos::ParameterList& multigrid, ModeSpectrum& out);

}  // namespace granet::solvers::detail
