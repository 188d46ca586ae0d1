// MUMPS's multifrontal LDL^T of a symmetric positive definite matrix (SYM = 1, no pivoting; or
// SYM = 2 with pivoting for an indefinite one), the matrix distributed as it is assembled
// (ICNTL(18) = 3), its elimination tree spread over every rank of the communicator. The
// sequential analysis (ICNTL(28) = 1) is the only one this build offers: Debian's MUMPS has
// neither PT-Scotch nor ParMETIS compiled in.
#include "mumps_factorization.hpp"

#include <dmumps_c.h>

#include <exception>
#include <new>

#include "granet/core/error.hpp"

namespace granet::solvers::detail {
namespace {

// MUMPS's documentation numbers its controls from 1.
MUMPS_INT& icntl(DMUMPS_STRUC_C& id, int i) { return id.icntl[i - 1]; }
int infog(const DMUMPS_STRUC_C& id, int i) { return id.infog[i - 1]; }

struct Ordering {
  const char* name;
  int code;  ///< ICNTL(7), and INFOG(7) once chosen
};
// The orderings of ICNTL(7) this build has (auto lets MUMPS choose among them), and the names
// of those INFOG(7) may report.
constexpr Ordering kOrderings[] = {{"auto", 7}, {"amd", 0}, {"amf", 2}, {"pord", 4}, {"qamd", 6},
                                   {"scotch", 3}, {"metis", 5}};
constexpr int kSelectable = 5;  // the first five can be asked for

int ordering_code(const std::string& name) {
  for (int k = 0; k < kSelectable; ++k)
    if (name == kOrderings[k].name) return kOrderings[k].code;
  throw InputError("solver parameters: 'Direct/MUMPS/Ordering' must be auto, amd, amf, pord or qamd, got '" + name +
                   "'");
}

std::string ordering_name(int code) {
  for (const Ordering& o : kOrderings)
    if (o.code == code && code != 7) return o.name;
  return "code " + std::to_string(code);
}

/// MUMPS's errors that more workspace (ICNTL(14)) cures (user's guide, section 8).
bool workspace_too_small(int code) { return code == -8 || code == -9 || code == -17 || code == -20; }

/// INFOG(1) < 0 as granet's errors; INFOG(2) is its detail.
[[noreturn]] void throw_error(const DMUMPS_STRUC_C& id, const std::string& phase) {
  const int code = infog(id, 1), detail = infog(id, 2);
  if (code == -13) throw std::bad_alloc();
  const std::string numbers = "INFOG(1) = " + std::to_string(code) + ", INFOG(2) = " + std::to_string(detail);
  std::string what = "failed";
  if (code == -10) what = "the matrix is numerically singular";
  else if (code == -6) what = "the matrix is structurally singular";
  else if (workspace_too_small(code) || code == -14 || code == -15) what = "its workspace is too small";
  else if (code == -16) what = "the order N is out of range";
  throw NumericalError("MUMPS " + phase + ": " + what + " (" + numbers + ")");
}

}  // namespace

void check_mumps_options(const MumpsOptions& options) {
  ordering_code(options.ordering);
  GRANET_REQUIRE(options.workspace_increase >= 0,
                 "solver parameters: 'Direct/MUMPS/Workspace Increase' must be >= 0, got " +
                     std::to_string(options.workspace_increase));
  GRANET_REQUIRE(options.low_rank_tolerance >= 0.0 && options.low_rank_tolerance < 1.0,
                 "solver parameters: 'Direct/MUMPS/Low Rank Tolerance' must lie in [0, 1)");
}

struct MumpsFactorization::Instance {
  DMUMPS_STRUC_C id{};
  DistributedTriangle entries;  // MUMPS keeps pointers into these until JOB = -2
  int rank = 0;
  bool initialised = false;
  int exceptions_at_start = std::uncaught_exceptions();
  ~Instance() {
    // JOB = -2 is collective. While an exception unwinds this rank alone, the other ranks are
    // elsewhere and a collective call would hang; granet's agreement ends the run instead
    // (docs/errors.md), and MUMPS's memory goes with the process.
    if (!initialised || std::uncaught_exceptions() > exceptions_at_start) return;
    id.job = -2;
    dmumps_c(&id);
  }
};

MumpsFactorization::MumpsFactorization(MPI_Comm comm, DistributedTriangle entries, const MumpsOptions& options)
    : instance_(std::make_unique<Instance>()) {
  check_mumps_options(options);
  Instance& in = *instance_;
  in.entries = std::move(entries);
  MPI_Comm_rank(comm, &in.rank);
  DMUMPS_STRUC_C& id = in.id;
  id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(comm));
  id.par = 1;  // the host (rank 0) works too
  id.sym = options.positive_definite ? 1 : 2;
  id.job = -1;
  dmumps_c(&id);
  if (infog(id, 1) < 0) throw_error(id, "initialisation");  // nothing to free yet
  in.initialised = true;
  icntl(id, 1) = -1;  // no error, diagnostic, global or statistics output
  icntl(id, 2) = -1;
  icntl(id, 3) = -1;
  icntl(id, 4) = 0;
  icntl(id, 5) = 0;   // assembled entries
  icntl(id, 18) = 3;  // distributed by the caller: each rank gives its own
  icntl(id, 7) = ordering_code(options.ordering);
  icntl(id, 28) = 1;  // sequential analysis
  icntl(id, 14) = options.workspace_increase;
  icntl(id, 20) = 0;  // dense right-hand sides on the host
  icntl(id, 21) = 0;  // the solution on the host, in place of the right-hand sides
  icntl(id, 10) = 0;  // no refinement by MUMPS: granet's refinement runs on the exact matrix
  if (options.low_rank_tolerance > 0) {
    icntl(id, 35) = 2;  // block low-rank factorization and solve
    id.cntl[6] = options.low_rank_tolerance;
  }
  id.n = in.entries.n;
  id.nnz_loc = static_cast<MUMPS_INT8>(in.entries.value.size());
  id.irn_loc = in.entries.row.data();
  id.jcn_loc = in.entries.column.data();
  id.a_loc = in.entries.value.data();
  id.job = 1;  // analysis
  dmumps_c(&id);
  if (infog(id, 1) < 0) fail("analysis");
  id.job = 2;  // factorization
  dmumps_c(&id);
  // MUMPS's estimate of its workspace is sometimes short: more, and again (the analysis stays).
  for (int retry = 0; retry < 3 && workspace_too_small(infog(id, 1)); ++retry) {
    icntl(id, 14) = 2 * icntl(id, 14) + 20;
    dmumps_c(&id);
  }
  if (infog(id, 1) < 0) fail("factorization");
  // SYM = 1 factors without pivoting whatever its input; a negative pivot means the matrix was
  // not positive definite, which CHOLMOD would have refused.
  if (options.positive_definite && infog(id, 12) > 0) {
    const std::string pivots = std::to_string(infog(id, 12));
    release();
    throw NumericalError("MUMPS factorization: the matrix is not positive definite (" + pivots +
                         " negative pivots, INFOG(12))");
  }
  // INFOG(29): entries in the factors (a negative value counts millions).
  const double entries_in_factors = infog(id, 29);
  statistics_.factor_entries = entries_in_factors < 0 ? -entries_in_factors * 1e6 : entries_in_factors;
  statistics_.peak_megabytes_per_rank = infog(id, 21);
  statistics_.operations = id.rinfog[2];
  statistics_.ordering = ordering_name(infog(id, 7));
}

MumpsFactorization::~MumpsFactorization() = default;

void MumpsFactorization::release() {
  if (!instance_->initialised) return;
  instance_->id.job = -2;
  dmumps_c(&instance_->id);
  instance_->initialised = false;
}

void MumpsFactorization::fail(const std::string& phase) {
  // INFOG is the same on every rank: all of them are here, and can free MUMPS's memory together.
  const DMUMPS_STRUC_C id = instance_->id;
  release();
  throw_error(id, phase);
}

void MumpsFactorization::solve(int n_rhs, double* bx) {
  DMUMPS_STRUC_C& id = instance_->id;
  if (instance_->rank == 0) {
    id.rhs = bx;
    id.nrhs = n_rhs;
    id.lrhs = id.n;
  }
  id.job = 3;
  dmumps_c(&id);
  if (infog(id, 1) < 0) throw_error(id, "solve");  // freed by the destructor once agreed
}

}  // namespace granet::solvers::detail
