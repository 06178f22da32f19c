// Fuzz target: a stimulus set's manifest.csv (docs/formats.md, "Stimulus manifest") through
// StimulusManifest::load, as the runner and `visemelab plan --stimuli` read it.
#include "fuzz_support.hpp"
#include "visemelab/stimuli/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vl::fuzz::Scratch::get().write("manifest.csv", vl::fuzz::bytes(data, size));
  vl::fuzz::parse_or_input_error([&] {
    const vl::StimulusManifest set = vl::StimulusManifest::load(path);
    for (const auto& e : set.entries())
      if (set.find(e.word, e.talker) == nullptr) __builtin_trap();
  });
  return 0;
}
