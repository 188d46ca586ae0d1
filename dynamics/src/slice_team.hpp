#pragma once
// A team of threads for the engine's force loop: `run(count, task)` calls task(s) once for
// every s in [0, count), on the calling thread and on the helper threads, and returns when all
// have finished. Which thread runs which s is left to chance; callers make each task's result
// independent of that (force_loop.cpp), so the team decides speed, never bits.
//
// Why not an OpenMP team: its barrier waits for every thread to arrive, so on a machine whose
// cores are busy (two samples side by side, other jobs) a helper that is not scheduled stalls
// every step for a scheduler quantum (measured: 10x slower than one thread). Here tasks are
// claimed one by one; the caller claims those a sleeping helper has not, and waits only for
// tasks already under way.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace granet::dynamics::detail {

class SliceTeam {
public:
  /// A team of the caller and `helpers` threads (started here, stopped by the destructor).
  explicit SliceTeam(unsigned helpers);
  ~SliceTeam();
  SliceTeam(const SliceTeam&) = delete;
  SliceTeam& operator=(const SliceTeam&) = delete;

  void run(std::size_t count, const std::function<void(std::size_t)>& task);

private:
  /// One call of run(): its tasks and the counts of those claimed and finished.
  struct Job {
    const std::function<void(std::size_t)>* task = nullptr;
    std::size_t count = 0;
    std::atomic<std::size_t> next{0}, done{0};
  };
  static void work_on(Job& job);
  void help();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::shared_ptr<Job> job_;                ///< the latest job (guarded by mutex_)
  std::atomic<std::uint64_t> generation_{0};  ///< counts the jobs posted
  bool stop_ = false;                       ///< guarded by mutex_
  std::vector<std::thread> helpers_;
};

}  // namespace granet::dynamics::detail
