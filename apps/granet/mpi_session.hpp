#pragma once
// MPI for the command line: initialised once in main, finalised on exit. Output goes
// through rank 0 only.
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

private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace granet::apps
