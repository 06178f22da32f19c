#include "visemelab/common/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vl {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

StderrProgress::StderrProgress(std::string label, std::size_t total, bool quiet)
    : label_(std::move(label)), total_(total), terminal_(::isatty(STDERR_FILENO) != 0), quiet_(quiet) {}

void StderrProgress::step(const std::string& item) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (quiet_) return;
  const double elapsed = watch_.elapsed_s();
  const double eta = done_ ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0.0;
  if (terminal_) {
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu ETA %s  %-16.16s", label_.c_str(), filled,
                 "##############################", width - filled, "", done_, total_, format_duration(eta).c_str(),
                 item.c_str());
  } else {
    std::fprintf(stderr, "%s: %zu/%zu %s (ETA %s)\n", label_.c_str(), done_, total_, item.c_str(),
                 format_duration(eta).c_str());
  }
  std::fflush(stderr);
}

void StderrProgress::note(const std::string& line) {
  std::lock_guard lock(mutex_);
  if (quiet_) return;
  // On a terminal the bar is on the current line: end it first so the note stands alone.
  std::fprintf(stderr, "%s%s: %s\n", terminal_ && done_ ? "\n" : "", label_.c_str(), line.c_str());
  std::fflush(stderr);
}

void StderrProgress::finish() {
  std::lock_guard lock(mutex_);
  if (quiet_) return;
  const double elapsed = watch_.elapsed_s();
  std::fprintf(stderr, "%s%s: %zu/%zu done in %s\n", terminal_ ? "\n" : "", label_.c_str(), done_, total_,
               format_duration(elapsed).c_str());
}

}  // namespace vl
