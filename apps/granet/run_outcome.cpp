#include "run_outcome.hpp"

#include <algorithm>
#include <iostream>

#include "exit_status.hpp"

namespace granet::apps {
namespace {

/// How long a failed rank waits for the others at the end before aborting the job [s].
constexpr double patience_seconds = 60.0;

const char* prefix_of(network::FailureKind kind) {
  switch (kind) {
    case network::FailureKind::input: return "granet: error: ";
    case network::FailureKind::io: return "granet: I/O error: ";
    case network::FailureKind::numerical: return "granet: numerical error: ";
    case network::FailureKind::internal:
    case network::FailureKind::none: break;
  }
  return "granet: internal error: ";
}

void print(const network::Failure& failure) {
  std::cerr << prefix_of(failure.kind) << (failure.rank > 0 ? "rank " + std::to_string(failure.rank) + ": " : "")
            << failure.message << std::endl;
}

}  // namespace

int exit_status_of(network::FailureKind kind) {
  switch (kind) {
    case network::FailureKind::none: return exit_ok;
    case network::FailureKind::input: return exit_input;
    case network::FailureKind::io: return exit_io;
    case network::FailureKind::numerical: return exit_numerical;
    case network::FailureKind::internal: break;
  }
  return exit_internal;
}

int finish_run(const MpiSession& mpi, const network::Failure& failure) {
  bool complete = true;
  const network::Failure agreed = network::agree_on_failure(mpi.agreement_comm(), failure, patience_seconds, &complete);
  if (!complete) {
    print(agreed);
    MPI_Abort(MPI_COMM_WORLD, exit_status_of(agreed.kind));
  }
  if (agreed) {
    if (mpi.is_root()) print(agreed);
    return exit_status_of(agreed.kind);
  }
  // No failure: a status set by a command (5, a relaxation that stopped early) is rank 0's.
  int status = command_exit_status();
  MPI_Allreduce(MPI_IN_PLACE, &status, 1, MPI_INT, MPI_MAX, mpi.agreement_comm());
  return status;
}

}  // namespace granet::apps
