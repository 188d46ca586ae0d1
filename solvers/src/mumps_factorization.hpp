#pragma once
// MUMPS (Debian's libmumps 5.5, through its C interface: Amesos2 13.2 here is built without it)
// factoring a symmetric (positive definite, or indefinite) matrix whose entries stay distributed
// over the ranks (ICNTL(18) = 3): each rank hands in the entries of its own rows, nothing is
// gathered. The right-hand sides and solutions are held on rank 0 (MUMPS's host).
// Trilinos-free interface.
#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace granet::solvers::detail {

/// The entries of one triangle of a symmetric matrix of order n that this rank contributes, in
/// MUMPS's own form (1-based global indices, 32-bit), each (row, column) pair given once over
/// all ranks (MUMPS sums repeated ones).
struct DistributedTriangle {
  int n = 0;
  std::vector<int> row, column;
  std::vector<double> value;
};

struct MumpsOptions {
  std::string ordering = "auto";  ///< auto, amd, amf, pord, qamd (Debian's MUMPS has no METIS/Scotch)
  int workspace_increase = 30;    ///< ICNTL(14), percent; doubled on each short-workspace error, three times
  double low_rank_tolerance = 0;  ///< > 0: block low-rank factorization (ICNTL(35), CNTL(7))
  /// SYM = 1, LDL^T without pivoting, a negative pivot an error; false: SYM = 2, LDL^T with
  /// pivoting, for a symmetric indefinite matrix (a shift inside the spectrum).
  bool positive_definite = true;
};

/// Throws InputError naming the parameter if `options` holds a value MUMPS does not take here.
void check_mumps_options(const MumpsOptions& options);

/// What MUMPS reports of its factorization (INFOG/RINFOG).
struct MumpsStatistics {
  double factor_entries = 0;           ///< INFOG(29): entries in the factors
  double peak_megabytes_per_rank = 0;  ///< INFOG(21): the largest memory one rank used
  double operations = 0;               ///< RINFOG(3): floating-point operations of the elimination
  std::string ordering;                ///< the ordering used (INFOG(7))
};

class MumpsFactorization {
public:
  /// Collective over `comm`: analysis and factorization of `entries` (taken over: MUMPS keeps
  /// pointers into them). Throws NumericalError (std::bad_alloc when MUMPS cannot allocate)
  /// on every rank alike, since MUMPS's INFOG is the same on every rank.
  MumpsFactorization(MPI_Comm comm, DistributedTriangle entries, const MumpsOptions& options);
  ~MumpsFactorization();
  MumpsFactorization(const MumpsFactorization&) = delete;
  MumpsFactorization& operator=(const MumpsFactorization&) = delete;

  /// Collective: solves A X = B in place; `bx` (n x n_rhs, column-major) holds B on entry and X
  /// on return, on rank 0 only (ignored elsewhere).
  void solve(int n_rhs, double* bx);

  const MumpsStatistics& statistics() const { return statistics_; }

private:
  /// JOB = -2, collectively: MUMPS's memory freed.
  void release();
  /// Frees MUMPS's memory and throws the error INFOG holds (the same on every rank).
  [[noreturn]] void fail(const std::string& phase);

  struct Instance;
  std::unique_ptr<Instance> instance_;
  MumpsStatistics statistics_;
};

}  // namespace granet::solvers::detail
