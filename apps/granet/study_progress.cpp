#include "study_progress.hpp"

#include <algorithm>
#include <cstdio>

namespace granet::apps {

std::string duration_text(double seconds) {
  char text[32];
  if (seconds < 120) std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
  else std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  return text;
}

StudyProgress::StudyProgress(std::size_t jobs, std::size_t series, std::size_t levels_per_series)
    : jobs_(std::max<std::size_t>(jobs, 1)), preparations_left_(series),
      levels_left_(series * (levels_per_series - 1)), total_(series * levels_per_series), activity_(jobs_) {}

void StudyProgress::running(std::size_t worker, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  activity_.at(worker) = text;
}

void StudyProgress::stored(std::size_t index, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (index == 0) {
    --preparations_left_;
    preparation_seconds_ += seconds;
    ++preparations_timed_;
  } else {
    --levels_left_;
    level_seconds_ += seconds;
    ++levels_timed_;
  }
}

void StudyProgress::already_stored(std::size_t preparations, std::size_t levels) {
  std::lock_guard<std::mutex> lock(mutex_);
  preparations_left_ -= preparations;
  levels_left_ -= levels;
}

std::string StudyProgress::line() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t done = total_ - preparations_left_ - levels_left_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string text = "study: " + std::to_string(done) + "/" + std::to_string(total_) + " states";
  for (const std::string& a : activity_)
    if (!a.empty()) text += " | " + a;
  text += " | " + duration_text(elapsed) + " elapsed, ";
  // Both kinds of work measured (or none left): the time left, the workers side by side.
  const bool known = (preparations_left_ == 0 || preparations_timed_ > 0) && (levels_left_ == 0 || levels_timed_ > 0);
  if (!known) return text + "time left: estimating";
  const double left = (preparations_left_ ? preparations_left_ * preparation_seconds_ / preparations_timed_ : 0.0) +
                      (levels_left_ ? levels_left_ * level_seconds_ / levels_timed_ : 0.0);
  return text + "about " + duration_text(left / static_cast<double>(jobs_)) + " left";
}

}  // namespace granet::apps
