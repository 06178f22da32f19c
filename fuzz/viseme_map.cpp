// Fuzz target: viseme maps (docs/formats.md, "Viseme map") through VisemeMap::load, as
// `visemelab analyze --visemes FILE` reads them.
#include "fuzz_support.hpp"
#include "visemelab/wordlists/viseme_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vl::fuzz::Scratch::get().write("visemes.json", vl::fuzz::bytes(data, size));
  vl::fuzz::parse_or_input_error([&] { vl::VisemeMap::load(path); });
  return 0;
}
