#pragma once
// MPI for the command line: initialised once in main, finalised on exit. Output goes
// through rank 0 only. Steps where ranks may fail alone run through `agreed` (docs/errors.md).
#include <mpi.h>

#include <functional>
#include <optional>
#include <utility>

namespace granet::apps {

class MpiSession {
public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  /// Runs `step` on every rank; if it fails on any, every rank throws the error of the lowest
  /// failing rank (solvers::agreed_step on the session's own communicator). Returns its value.
  template <class Step>
  auto agreed(Step&& step) const {
    std::optional<decltype(step())> value;
    run_agreed([&] { value.emplace(step()); });
    return std::move(*value);
  }
  void run_agreed(const std::function<void()>& step) const;

  /// A duplicate of MPI_COMM_WORLD for the agreements, so that they never match a collective
  /// of Trilinos'.
  MPI_Comm agreement_comm() const { return agreement_comm_; }

private:
  int rank_ = 0;
  int size_ = 1;
  MPI_Comm agreement_comm_ = MPI_COMM_NULL;
};

}  // namespace granet::apps
