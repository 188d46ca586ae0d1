#pragma once
// MPI for the command line: initialised once in main, finalised on exit. Output goes
// through rank 0 only. Steps where ranks may fail alone run through `agreed` (docs/errors.md).
#include <mpi.h>

#include <functional>
#include <optional>
#include <utility>

namespace granet::apps {

/// Before MPI_Init in a process not started by mpiexec: a singleton needs no daemon and no
/// network transport (sets only what the user has not set).
void prefer_singleton_transport();

class MpiSession {
public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  /// A duplicate of MPI_COMM_WORLD for the agreements, so that they never match a collective
  /// of Trilinos'.
  MPI_Comm agreement_comm() const { return agreement_comm_; }

private:
  int rank_ = 0;
  int size_ = 1;
  MPI_Comm agreement_comm_ = MPI_COMM_NULL;
};

/// The communicator of the agreed steps: the session's duplicate on the command line,
/// MPI_COMM_WORLD for callers without a session (the Python module, whose MPI is mpi4py's).
MPI_Comm agreement_comm();

/// Runs `step` on every rank; if it fails on any, every rank throws the error of the lowest
/// failing rank (network::agreed_step on agreement_comm()).
void run_agreed(const std::function<void()>& step);

/// run_agreed for a step with a value: returns it on every rank.
template <class Step>
auto agreed(Step&& step) {
  std::optional<decltype(step())> value;
  run_agreed([&] { value.emplace(step()); });
  return std::move(*value);
}

}  // namespace granet::apps
