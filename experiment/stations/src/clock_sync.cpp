#include "visemelab/stations/clock_sync.hpp"

#include <algorithm>

namespace vl::stations {

void ClockSyncEstimator::add(const ClockSample& s) {
  if (s.rtt_s() >= 0) samples_.push_back(s);
}

std::optional<ClockSample> ClockSyncEstimator::best() const {
  if (samples_.empty()) return std::nullopt;
  return *std::min_element(samples_.begin(), samples_.end(),
                           [](const ClockSample& a, const ClockSample& b) { return a.rtt_s() < b.rtt_s(); });
}

}  // namespace vl::stations
