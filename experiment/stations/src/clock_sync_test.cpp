#include "visemelab/stations/clock_sync.hpp"

#include <gtest/gtest.h>

namespace vl::stations {
namespace {

TEST(ClockSync, TheRoundTripWithTheSmallestRttGivesTheOffset) {
  // Coordinator clock = station clock + 5 s. Each sample: symmetric 1 ms paths plus a
  // queueing delay on the way back that skews its offset estimate by half the delay.
  ClockSyncEstimator est;
  EXPECT_FALSE(est.best());
  const double true_offset_s = 5.0;
  const double delays_s[] = {0.030, 0.004, 0.0, 0.012};
  double t = 100;
  for (double q : delays_s) {
    const double coordinator_s = t + 0.001 + true_offset_s;
    est.add({t, coordinator_s, t + 0.002 + q});
    t += 1;
  }
  est.add({t, t + 5, t - 0.001});  // a pong before its ping: dropped
  EXPECT_EQ(est.samples(), 4);
  const auto best = est.best();
  ASSERT_TRUE(best);
  EXPECT_NEAR(best->rtt_s(), 0.002, 1e-12);
  EXPECT_NEAR(best->offset_s(), true_offset_s, 1e-9);
  // The skewed ones would have been off by half their queueing delay.
  EXPECT_NEAR(ClockSample({100, 105.001, 100.032}).offset_s(), true_offset_s - 0.015, 1e-9);
}

}  // namespace
}  // namespace vl::stations
