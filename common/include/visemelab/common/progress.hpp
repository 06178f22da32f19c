// Progress of long work, behind one interface so that a library reports and the caller decides
// where it goes. Libraries take a `Progress&` (or build a StderrProgress from a `quiet` option);
// tests pass a recording implementation.
//
// StderrProgress: a redrawn bar with count and ETA when stderr is a terminal, plain
// "stimuli: 12/264 bin (ETA 1m05s)" lines otherwise (logs, CI); note() lines pass through as
// "label: text".
//   vl::StderrProgress p("stimuli", words.size());
//   p.step("bin");            // thread-safe
//   p.note("iteration 3 cost 0.0123");
//   p.finish();
#pragma once
#include <cstddef>
#include <mutex>
#include <string>

#include "visemelab/common/clock.hpp"

namespace vl {

class Progress {
 public:
  virtual ~Progress() = default;
  /// One item of the total is done. Implementations are thread-safe.
  virtual void step(const std::string& item) = 0;
  /// A line of news that is not an item (an optimiser's iteration, a warning).
  virtual void note(const std::string& line) = 0;
  /// All items are done.
  virtual void finish() = 0;
};

class StderrProgress final : public Progress {
 public:
  StderrProgress(std::string label, std::size_t total, bool quiet = false);
  void step(const std::string& item) override;
  void note(const std::string& line) override;
  void finish() override;
  std::size_t done() const { return done_; }

 private:
  std::string label_;
  std::size_t total_, done_ = 0;
  bool terminal_, quiet_;
  Stopwatch watch_;
  std::mutex mutex_;
};

/// "1m05s", "42s".
std::string format_duration(double seconds);

}  // namespace vl
