// Fuzz target: the Praat TextGrid reader (docs/formats.md, "Segments CSV"), what `--segments
// x.TextGrid` reads: Praat's and forced aligners' files, long and short text forms.
#include "fuzz_support.hpp"
#include "visemelab/synthesis/segments.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vl::fuzz::parse_or_input_error(
      [&] { vl::parse_textgrid(std::string(vl::fuzz::bytes(data, size)), "fuzz.TextGrid"); });
  return 0;
}
