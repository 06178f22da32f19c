// What the tongue-fit tests share: the bundled baseline set, its head and its tongue model, each
// built once per test program.
#pragma once
#include <string>

#include "visemelab/head/head.hpp"
#include "visemelab/head/tongue_model.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::training::testing {

inline const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
inline const head::Head& head() {
  static const head::Head h(baseline());
  return h;
}
inline const head::TongueModel& model() {
  static const head::TongueModel m(head());
  return m;
}

}  // namespace vl::training::testing
