#include "visemelab/stimuli/progress.hpp"

#include <unistd.h>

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

Progress::Progress(std::string label, std::size_t total, bool quiet)
    : label_(std::move(label)), total_(total), terminal_(::isatty(STDERR_FILENO) != 0), quiet_(quiet),
      start_(std::chrono::steady_clock::now()) {}

void Progress::step(const std::string& item) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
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

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%s: %zu/%zu done in %s\n", terminal_ ? "\n" : "", label_.c_str(), done_, total_,
               format_duration(elapsed).c_str());
}

}  // namespace vl
