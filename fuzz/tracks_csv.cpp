// Fuzz target: the tracks CSV reader (docs/formats.md, "Tracks CSV"), measured tracks for training.
#include "fuzz_support.hpp"
#include "visemelab/synthesis/tracks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vl::fuzz::parse_or_input_error(
      [&] { vl::parse_tracks_csv(std::string(vl::fuzz::bytes(data, size)), "fuzz.tracks.csv"); });
  return 0;
}
