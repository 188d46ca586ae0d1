#include "granet/network/rank_agreement.hpp"

#include <chrono>
#include <new>
#include <thread>
#include <vector>

#include "granet/core/error.hpp"

namespace granet::network {
namespace {

using Clock = std::chrono::steady_clock;

/// Completes a non-blocking collective: spins briefly (most agreements are immediate), then
/// sleeps between tests, up to 20 ms. Gives up after `patience_seconds` (> 0) and says so.
bool wait_for(MPI_Request& request, double patience_seconds) {
  const auto start = Clock::now();
  auto pause = std::chrono::microseconds(50);
  for (int tests = 0;; ++tests) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return true;
    if (patience_seconds > 0.0 && std::chrono::duration<double>(Clock::now() - start).count() > patience_seconds)
      return false;
    if (tests > 1000) {
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::microseconds(20000));
    }
  }
}

}  // namespace

Failure describe_failure(std::exception_ptr error, int rank) {
  Failure f;
  f.rank = rank;
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    f = {FailureKind::input, e.what(), rank};
  } catch (const IoError& e) {
    f = {FailureKind::io, e.what(), rank};
  } catch (const NumericalError& e) {
    f = {FailureKind::numerical, e.what(), rank};
  } catch (const std::bad_alloc&) {
    f = {FailureKind::internal, "out of memory", rank};
  } catch (const std::exception& e) {
    f = {FailureKind::internal, e.what(), rank};
  } catch (...) {
    f = {FailureKind::internal, "unknown exception", rank};
  }
  return f;
}

void throw_failure(const Failure& failure) {
  const std::string message = (failure.rank > 0 ? "rank " + std::to_string(failure.rank) + ": " : "") + failure.message;
  switch (failure.kind) {
    case FailureKind::input: throw InputError(message);
    case FailureKind::io: throw IoError(message);
    case FailureKind::numerical: throw NumericalError(message);
    case FailureKind::internal:
    case FailureKind::none: break;
  }
  throw InternalError(message);
}

Failure agree_on_failure(MPI_Comm comm, const Failure& mine, double patience_seconds, bool* complete) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  if (complete) *complete = true;
  // The lowest failing rank (size if none) speaks for all.
  const int candidate = mine ? rank : size;
  int speaker = size;
  MPI_Request request;
  MPI_Iallreduce(&candidate, &speaker, 1, MPI_INT, MPI_MIN, comm, &request);
  if (!wait_for(request, mine ? patience_seconds : 0.0)) {
    if (complete) *complete = false;
    return mine;
  }
  if (speaker == size) return {};
  // Everyone has arrived: the kind and the message follow from the speaker.
  int header[2] = {static_cast<int>(mine.kind), static_cast<int>(mine.message.size())};
  MPI_Bcast(header, 2, MPI_INT, speaker, comm);
  std::vector<char> text(mine.message.begin(), mine.message.end());
  text.resize(static_cast<std::size_t>(header[1]));
  if (header[1] > 0) MPI_Bcast(text.data(), header[1], MPI_CHAR, speaker, comm);
  return {static_cast<FailureKind>(header[0]), std::string(text.begin(), text.end()), speaker};
}

void agreed_step(MPI_Comm comm, const std::function<void()>& step) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  Failure mine;
  try {
    step();
  } catch (...) {
    mine = describe_failure(std::current_exception(), rank);
  }
  const Failure agreed = agree_on_failure(comm, mine);
  if (agreed) throw_failure(agreed);
}

}  // namespace granet::network
