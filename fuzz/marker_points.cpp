// Fuzz target: where markers sit on the head, POINTS.json (docs/formats.md, "POINTS.json"), as
// `visemelab fit-markers --points` reads it.
#include "fuzz_support.hpp"
#include "visemelab/training/markers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vl::fuzz::parse_or_input_error(
      [&] { vl::training::parse_marker_points(std::string(vl::fuzz::bytes(data, size)), "fuzz.points.json"); });
  return 0;
}
