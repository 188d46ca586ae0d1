#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace granet::apps {

ProgressSink& progress_sink() {
  static ProgressSink sink;
  return sink;
}

ProgressLine::ProgressLine(bool enabled, double interval_seconds)
    : enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0), interval_(interval_seconds),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

double ProgressLine::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::update(const std::string& text) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (const ProgressSink& sink = progress_sink(); sink.emit) {
    if (since < sink.interval_seconds && shown_) return;
    last_ = now;
    shown_ = true;
    sink.emit(text);
    return;
  }
  if (terminal_) {
    if (since < 0.2 && shown_) return;
    std::fprintf(stderr, "\r\033[K%s", text.c_str());
  } else {
    if (since < interval_ && shown_) return;
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
  last_ = now;
  shown_ = true;
}

void ProgressLine::finish() {
  if (enabled_ && terminal_ && shown_ && !progress_sink().emit) std::fprintf(stderr, "\n");
  shown_ = false;
}

}  // namespace granet::apps
