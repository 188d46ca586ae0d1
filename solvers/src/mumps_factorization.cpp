// MUMPS's multifrontal LDL^T of a symmetric positive definite matrix (SYM = 1, no pivoting),
// the matrix distributed as it is assembled (ICNTL(18) = 3), its elimination tree spread over
// every rank of the communicator. The sequential analysis (ICNTL(28) = 1) is the only one this
// build offers: Debian's MUMPS has neither PT-Scotch nor ParMETIS compiled in.
#include "mumps_factorization.hpp"

#include <dmumps_c.h>

#include <algorithm>
#include <climits>
#include <new>

#include "granet/core/error.hpp"

namespace granet::solvers::detail {
namespace {

// MUMPS's documentation numbers its controls from 1.
MUMPS_INT& icntl(DMUMPS_STRUC_C& id, int i) { return id.icntl[i - 1]; }
int infog(const DMUMPS_STRUC_C& id, int i) { return id.infog[i - 1]; }

int ordering_code(const std::string& name) {
  if (name == "auto") return 7;
  if (name == "amd") return 0;
  if (name == "amf") return 2;
  if (name == "pord") return 4;
  if (name == "qamd") return 6;
  throw InputError("solver parameters: 'Direct/MUMPS/Ordering' must be auto, amd, amf, pord or qamd, got '" + name +
                   "'");
}

std::string ordering_name(int code) {
  switch (code) {
    case 0: return "amd";
    case 2: return "amf";
    case 3: return "scotch";
    case 4: return "pord";
    case 5: return "metis";
    case 6: return "qamd";
    default: return "code " + std::to_string(code);
  }
}

/// INFOG(1) < 0 as granet's errors; INFOG(2) is its detail (MUMPS user's guide, section 8).
[[noreturn]] void throw_error(const DMUMPS_STRUC_C& id, const std::string& phase) {
  const int code = infog(id, 1), detail = infog(id, 2);
  if (code == -13) throw std::bad_alloc();
  const std::string numbers = "INFOG(1) = " + std::to_string(code) + ", INFOG(2) = " + std::to_string(detail);
  std::string what;
  if (code == -10) what = "the matrix is numerically singular";
  else if (code == -6) what = "the matrix is structurally singular";
  else if (code == -8 || code == -9 || code == -14 || code == -15 || code == -17 || code == -20)
    what = "its workspace is too small";
  else if (code == -16) what = "the order N is out of range";
  else what = "failed";
  throw NumericalError("MUMPS " + phase + ": " + what + " (" + numbers + ")");
}

bool workspace_too_small(int code) { return code == -8 || code == -9; }

}  // namespace

struct MumpsFactorization::Instance {
  DMUMPS_STRUC_C id{};
  bool initialised = false;
  std::vector<MUMPS_INT> row, column;  // 1-based, alive until MUMPS is done with them
  std::vector<double> value;
  std::vector<double> rhs;             // host only: B in, X out
  ~Instance() {
    if (!initialised) return;
    id.job = -2;  // JOB_END: frees MUMPS's memory; collective like every other job
    dmumps_c(&id);
  }
};

MumpsFactorization::MumpsFactorization(MPI_Comm comm, const DistributedTriangle& entries, const MumpsOptions& options)
    : instance_(std::make_unique<Instance>()) {
  const int ordering = ordering_code(options.ordering);
  GRANET_REQUIRE(entries.n > 0 && entries.n <= INT_MAX,
                 "MUMPS: the order " + std::to_string(entries.n) + " does not fit MUMPS's 32-bit indices");
  DMUMPS_STRUC_C& id = instance_->id;
  id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(comm));
  id.par = 1;  // the host (rank 0) works too
  id.sym = 1;  // symmetric positive definite
  id.job = -1;
  dmumps_c(&id);
  if (infog(id, 1) < 0) throw_error(id, "initialisation");
  instance_->initialised = true;
  icntl(id, 1) = -1;  // no error, diagnostic, global or statistics output
  icntl(id, 2) = -1;
  icntl(id, 3) = -1;
  icntl(id, 4) = 0;
  icntl(id, 5) = 0;   // assembled entries
  icntl(id, 18) = 3;  // distributed by the caller: each rank gives its own
  icntl(id, 7) = ordering;
  icntl(id, 28) = 1;  // sequential analysis
  icntl(id, 14) = options.workspace_increase;
  icntl(id, 20) = 0;  // dense right-hand sides on the host
  icntl(id, 21) = 0;  // the solution on the host, in place of the right-hand sides
  icntl(id, 10) = 0;  // no refinement by MUMPS: granet's refinement runs on the exact matrix
  if (options.low_rank_tolerance > 0) {
    icntl(id, 35) = 2;  // block low-rank factorization and solve
    id.cntl[6] = options.low_rank_tolerance;
  }
  const std::size_t count = entries.value.size();
  instance_->row.resize(count);
  instance_->column.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    instance_->row[k] = static_cast<MUMPS_INT>(entries.row[k] + 1);
    instance_->column[k] = static_cast<MUMPS_INT>(entries.column[k] + 1);
  }
  instance_->value = entries.value;
  id.n = static_cast<MUMPS_INT>(entries.n);
  id.nnz_loc = static_cast<MUMPS_INT8>(count);
  id.irn_loc = instance_->row.data();
  id.jcn_loc = instance_->column.data();
  id.a_loc = instance_->value.data();
  id.job = 4;  // analysis and factorization
  dmumps_c(&id);
  // MUMPS's estimate of its workspace is sometimes short (INFOG(1) = -8, -9): more, and again.
  for (int retry = 0; retry < 3 && workspace_too_small(infog(id, 1)); ++retry) {
    icntl(id, 14) *= 2;
    id.job = 2;
    dmumps_c(&id);
  }
  if (infog(id, 1) < 0) throw_error(id, "factorization");
  const double entries_in_factors = infog(id, 29);
  statistics_.factor_entries = entries_in_factors < 0 ? -entries_in_factors * 1e6 : entries_in_factors;
  statistics_.peak_megabytes_per_rank = infog(id, 21);
  statistics_.total_megabytes = infog(id, 22);
  statistics_.flops = id.rinfog[2];
  statistics_.ordering = ordering_name(infog(id, 7));
}

MumpsFactorization::~MumpsFactorization() = default;

void MumpsFactorization::solve(int n_rhs, const double* b, double* x) {
  DMUMPS_STRUC_C& id = instance_->id;
  int rank = 0;
  MPI_Comm_rank(MPI_Comm_f2c(id.comm_fortran), &rank);
  if (rank == 0) {
    const std::size_t length = static_cast<std::size_t>(id.n) * static_cast<std::size_t>(n_rhs);
    instance_->rhs.assign(b, b + length);
    id.rhs = instance_->rhs.data();
    id.nrhs = n_rhs;
    id.lrhs = id.n;
  }
  id.job = 3;
  dmumps_c(&id);
  if (infog(id, 1) < 0) throw_error(id, "solve");
  if (rank == 0) std::copy(instance_->rhs.begin(), instance_->rhs.end(), x);
}

}  // namespace granet::solvers::detail
