// The plan and the simulated observers draw through the project's one seeded random source
// (visemelab/common/random.hpp); plan.cpp still names it detail::SeededRandom.
#pragma once
#include "visemelab/common/random.hpp"

namespace vl::detail {
using vl::derive_seed;
using vl::SeededRandom;
}  // namespace vl::detail
