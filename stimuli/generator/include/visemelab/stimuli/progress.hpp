// Progress for long batch work on stderr: a redrawn bar with count and ETA when stderr is a
// terminal, plain "stimuli: 12/264 bin (ETA 1m05s)" lines otherwise (logs, CI).
//   vl::Progress p("stimuli", words.size());
//   p.step("bin");            // thread-safe
//   p.finish();
#pragma once
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace vl {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool quiet = false);
  void step(const std::string& item);
  void finish();
  std::size_t done() const { return done_; }

 private:
  std::string label_;
  std::size_t total_, done_ = 0;
  bool terminal_, quiet_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

/// "1m05s", "42s".
std::string format_duration(double seconds);

}  // namespace vl
