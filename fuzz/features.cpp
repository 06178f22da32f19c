// Fuzz target: a visible-speech features folder (docs/formats.md §13) through
// VisibleFeatures::load, as `simulate --observer visible:DIR` reads it.
//
// Input: features.json, a line "=====", then features.csv.
#include "fuzz_support.hpp"
#include "visemelab/features/visible_features.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parts = vl::fuzz::split_parts(vl::fuzz::bytes(data, size), 2);
  const auto& scratch = vl::fuzz::Scratch::get();
  scratch.clear();
  scratch.write("features.json", parts[0]);
  scratch.write("features.csv", parts[1]);
  vl::fuzz::parse_or_input_error([&] {
    const vl::features::VisibleFeatures f = vl::features::VisibleFeatures::load(scratch.dir());
    for (const auto& c : f.clips) {
      if (f.find(c.talker, c.word) != &c || !f.talker(c.talker)) __builtin_trap();
      for (const auto& frame : c.appearance)
        if (frame.size() != f.appearance_names.size()) __builtin_trap();
      for (const auto& frame : c.geometry)
        if (frame.size() != f.geometry_names.size()) __builtin_trap();
    }
  });
  return 0;
}
