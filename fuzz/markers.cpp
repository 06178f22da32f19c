// Fuzz target: measured marker positions, MARKERS.csv (docs/formats.md, "MARKERS.csv"), as
// `visemelab fit-markers --markers` reads them.
#include "fuzz_support.hpp"
#include "visemelab/training/markers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vl::fuzz::parse_or_input_error(
      [&] { vl::training::parse_markers_csv(std::string(vl::fuzz::bytes(data, size)), "fuzz.markers.csv"); });
  return 0;
}
