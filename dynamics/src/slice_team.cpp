// The force loop's thread team (slice_team.hpp).
#include "slice_team.hpp"

namespace granet::dynamics::detail {

SliceTeam::SliceTeam(unsigned helpers) {
  helpers_.reserve(helpers);
  for (unsigned k = 0; k < helpers; ++k) helpers_.emplace_back([this] { help(); });
}

SliceTeam::~SliceTeam() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

void SliceTeam::work_on(Job& job) {
  for (;;) {
    const std::size_t s = job.next.fetch_add(1, std::memory_order_relaxed);
    if (s >= job.count) return;
    (*job.task)(s);
    job.done.fetch_add(1, std::memory_order_release);
  }
}

void SliceTeam::run(std::size_t count, const std::function<void(std::size_t)>& task) {
  auto job = std::make_shared<Job>();
  job->task = &task;
  job->count = count;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  work_on(*job);
  // Only tasks a helper has claimed remain; wait for them (they are running).
  while (job->done.load(std::memory_order_acquire) < count) std::this_thread::yield();
}

void SliceTeam::help() {
  std::uint64_t seen = 0;
  for (;;) {
    // Spin briefly for the next job (the engine posts two per step), then sleep.
    for (int k = 0; k < 2000 && generation_.load(std::memory_order_acquire) == seen; ++k) std::this_thread::yield();
    std::shared_ptr<Job> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_.load(std::memory_order_relaxed) != seen; });
      if (stop_) return;
      seen = generation_.load(std::memory_order_relaxed);
      job = job_;
    }
    // A job whose tasks the caller has all claimed already is left at once; `task` is only
    // called for a claimed task, while its run() still waits for it.
    work_on(*job);
  }
}

}  // namespace granet::dynamics::detail
