// Fuzz target: the WAV header check of `visemelab align` (docs/formats.md §3, "Aligned
// recordings"), which reads the natural talker's recordings. An accepted header must describe a
// fmt chunk the reader can use; a refused one must be an InputError naming the file.
#include "fuzz_support.hpp"
#include "visemelab/alignment/recording.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vl::fuzz::parse_or_input_error(
      [&] { vl::align::check_wav_header(std::string(vl::fuzz::bytes(data, size)), "fuzz.wav"); });
  return 0;
}
