#include "visemelab/common/clock.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <thread>

#include "visemelab/common/progress.hpp"

namespace vl {

TEST(Clock, StopwatchMeasuresTheMonotonicClock) {
  const Stopwatch watch;
  const double t0 = monotonic_now_s();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const double waited_s = watch.elapsed_s();
  EXPECT_GE(waited_s, 0.029);
  EXPECT_LT(waited_s, 5.0);
  EXPECT_GE(monotonic_now_s() - t0, 0.029);
}

TEST(Clock, UtcIsIso8601WithMilliseconds) {
  EXPECT_TRUE(std::regex_match(utc_now_iso8601(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)")))
      << utc_now_iso8601();
}

TEST(Progress, FormatsDurationsAndCountsSteps) {
  EXPECT_EQ(format_duration(65.2), "1m05s");
  EXPECT_EQ(format_duration(42.4), "42s");
  EXPECT_EQ(format_duration(-3), "0s");
  StderrProgress quiet("test", 3, /*quiet=*/true);
  quiet.step("a");
  quiet.step("b");
  quiet.note("ignored when quiet");
  EXPECT_EQ(quiet.done(), 2u);
}

}  // namespace vl
