#pragma once
// Progress of a study's DEM phase, shared by its worker threads: what each one is doing, the
// states stored so far, and the time left estimated from the measured preparation and level
// times.
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

namespace granet::apps {

class StudyProgress {
public:
  /// `levels_per_series`: stored states per series, the prepared one included.
  StudyProgress(std::size_t jobs, std::size_t series, std::size_t levels_per_series);
  void running(std::size_t worker, const std::string& text);
  /// A state stored by `worker`: index 0 is a preparation, the others levels.
  void stored(std::size_t index, double seconds);
  /// States a rerun found already stored (not counted in the estimate of the time left).
  void already_stored(std::size_t preparations, std::size_t levels);
  /// One line: states done, each worker's activity, elapsed time and the time left.
  std::string line() const;

private:
  mutable std::mutex mutex_;
  std::size_t jobs_;
  std::size_t preparations_left_, levels_left_;
  std::size_t total_;
  std::vector<std::string> activity_;
  double preparation_seconds_ = 0, level_seconds_ = 0;
  std::size_t preparations_timed_ = 0, levels_timed_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// "42 s", "12 min", "1.5 h".
std::string duration_text(double seconds);

}  // namespace granet::apps
