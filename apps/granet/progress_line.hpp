#pragma once
// Progress of long runs on stderr: one rewritten line on a terminal, plain lines every few
// seconds otherwise (logs, CI).
#include <chrono>
#include <functional>
#include <string>

namespace granet::apps {

/// Where progress goes instead of stderr when `emit` is set (the Python module: a callback or
/// `logging`): each due line, at most every `interval_seconds`.
struct ProgressSink {
  std::function<void(const std::string&)> emit;
  double interval_seconds = 1.0;
};
/// The process's sink; unset by default.
ProgressSink& progress_sink();

class ProgressLine {
public:
  /// `enabled` false: silent. `interval` between plain lines when stderr is not a terminal.
  explicit ProgressLine(bool enabled, double interval_seconds = 10.0);
  ~ProgressLine();
  /// Shows `text` if due (always on a terminal, at most every `interval` otherwise).
  void update(const std::string& text);
  /// Ends the line on a terminal.
  void finish();
  double elapsed() const;

private:
  bool enabled_, terminal_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
  bool shown_ = false;
};

}  // namespace granet::apps
