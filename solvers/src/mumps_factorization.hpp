#pragma once
// MUMPS (Debian's libmumps 5.5, through its C interface: Amesos2 13.2 here is built without it)
// factoring a symmetric positive definite matrix whose entries stay distributed over the ranks
// (ICNTL(18) = 3): each rank hands in the entries of its own rows, nothing is gathered. The
// right-hand sides and solutions are held on rank 0 (MUMPS's host). Trilinos-free interface.
#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace granet::solvers::detail {

/// The entries (row, column, value) of one triangle of a symmetric matrix of order n that this
/// rank contributes, 0-based global indices, each (r, c) pair given once over all ranks.
struct DistributedTriangle {
  long long n = 0;
  std::vector<long long> row, column;
  std::vector<double> value;
};

struct MumpsOptions {
  std::string ordering = "auto";  ///< auto, amd, amf, qamd, pord (Debian's MUMPS has no METIS/Scotch)
  int workspace_increase = 30;    ///< ICNTL(14), percent; doubled on each -8/-9 error, three times
  double low_rank_tolerance = 0;  ///< > 0: block low-rank factorization (ICNTL(35), CNTL(7))
};

/// What MUMPS reports of its factorization (INFOG/RINFOG).
struct MumpsStatistics {
  double factor_entries = 0;           ///< INFOG(29): entries in the factors (after compression)
  double peak_megabytes_per_rank = 0;  ///< INFOG(21): the largest memory one rank used
  double total_megabytes = 0;          ///< INFOG(22): summed over the ranks
  double flops = 0;                    ///< RINFOG(3): the elimination's operations
  std::string ordering;                ///< the ordering used (INFOG(7))
};

class MumpsFactorization {
public:
  /// Collective over `comm`: analysis and factorization. Throws NumericalError (InputError for
  /// an unknown ordering, std::bad_alloc when MUMPS cannot allocate) on every rank alike, since
  /// MUMPS's INFOG is the same on every rank.
  MumpsFactorization(MPI_Comm comm, const DistributedTriangle& entries, const MumpsOptions& options);
  ~MumpsFactorization();
  MumpsFactorization(const MumpsFactorization&) = delete;
  MumpsFactorization& operator=(const MumpsFactorization&) = delete;

  /// Collective: solves A X = B; b and x (n x n_rhs, column-major) are read and written on
  /// rank 0 only (may be null elsewhere).
  void solve(int n_rhs, const double* b, double* x);

  const MumpsStatistics& statistics() const { return statistics_; }

private:
  struct Instance;
  std::unique_ptr<Instance> instance_;
  MumpsStatistics statistics_;
};

}  // namespace granet::solvers::detail
