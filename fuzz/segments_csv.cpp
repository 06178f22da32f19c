// Fuzz target: the segments CSV reader (docs/formats.md, "Segments CSV"), what `visemelab tracks
// --segments`, `render` and the training corpus read. A parsed input is written back and must
// read back as the same segments.
#include <sstream>

#include "fuzz_support.hpp"
#include "visemelab/synthesis/segments.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vl::fuzz::parse_or_input_error([&] {
    const vl::Segments segs = vl::parse_segments_csv(std::string(vl::fuzz::bytes(data, size)), "fuzz.csv");
    std::ostringstream out;
    vl::write_segments_csv(out, segs);
    const vl::Segments again = vl::parse_segments_csv(out.str(), "fuzz-rewritten.csv");
    if (again.size() != segs.size()) __builtin_trap();
    for (std::size_t i = 0; i < segs.size(); ++i)
      if (again[i].phoneme != segs[i].phoneme || again[i].start_s != segs[i].start_s || again[i].end_s != segs[i].end_s)
        __builtin_trap();
  });
  return 0;
}
