#include "visemelab/runner/clock.hpp"

#include <thread>

namespace vl::runner {

void sleep_until(TimePoint t) { std::this_thread::sleep_until(t); }

}  // namespace vl::runner
