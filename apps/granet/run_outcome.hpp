#pragma once
// The end of every run: one exit status on all ranks and one message, from rank 0 (README,
// "Exit status"; docs/errors.md).
#include "granet/network/rank_agreement.hpp"
#include "mpi_session.hpp"

namespace granet::apps {

/// The exit status of a failure of this kind.
int exit_status_of(network::FailureKind kind);

/// Agrees with the other ranks on `failure` (this rank's, or none) and on the commands' own
/// status (command_exit_status), prints the message on rank 0 and returns the status every
/// rank exits with. A rank that has failed waits a minute for the others; if they never
/// come (stuck in a collective the failure made it skip), it prints its message itself and
/// aborts the job with its status: the last resort, for a divergence no agreed step covers.
int finish_run(const MpiSession& mpi, const network::Failure& failure);

}  // namespace granet::apps
