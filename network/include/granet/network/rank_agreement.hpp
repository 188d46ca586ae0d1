#pragma once
// Errors every rank agrees on (docs/errors.md, "Failures on one rank"). A failure that only
// some ranks meet — a read, the rank-0 factorization or solve, a write, an allocation — must
// not leave the other ranks waiting in the next collective. Each place where ranks may diverge
// runs as one `agreed_step`: every rank catches its own exception, the ranks agree on the
// failure of the lowest failing rank, and every rank throws that same error. main() ends with
// one more agreement on the outcome, so that all ranks exit with the same status and rank 0
// prints the one message.
#include <mpi.h>

#include <exception>
#include <functional>
#include <string>

namespace granet::network {

/// The kinds of failure, as the exit statuses tell them apart (README, "Exit status").
enum class FailureKind : int { none = 0, input, io, numerical, internal };

struct Failure {
  FailureKind kind = FailureKind::none;
  std::string message;
  int rank = -1;  ///< the rank that failed (the lowest, after an agreement)
  explicit operator bool() const { return kind != FailureKind::none; }
};

/// What the exception `error` is, by its type (InputError, IoError, NumericalError; anything
/// else, std::bad_alloc included, is internal), with its message.
Failure describe_failure(std::exception_ptr error, int rank);

/// Throws the exception type of `failure.kind` with its message, which starts "rank R: " when
/// the failure was not rank 0's.
[[noreturn]] void throw_failure(const Failure& failure);

/// Collective over `comm`: each rank passes its own failure (or none) and every rank gets the
/// failure of the lowest failing rank, or none. Waits by polling with short sleeps, so a rank
/// that waits for a long serial run on another (the DEM on rank 0) does not spin a core.
/// `patience_seconds` > 0: a rank that has failed waits at most that long for the others and
/// then returns its own failure with `complete` false (the others are stuck elsewhere).
Failure agree_on_failure(MPI_Comm comm, const Failure& mine, double patience_seconds = 0.0, bool* complete = nullptr);

/// Runs `step` on every rank of `comm` and makes its failure collective: if it throws on any
/// rank, every rank throws the error of the lowest failing rank. `step` itself must not call
/// collectives of `comm` (a rank that has thrown would not join them).
void agreed_step(MPI_Comm comm, const std::function<void()>& step);

}  // namespace granet::network
