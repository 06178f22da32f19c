// Fuzz target: parameter sets (docs/formats.md, "Parameter sets") through ParameterSet::load,
// as `--params FILE` reads them. A set that loads is saved and must load again.
#include "fuzz_support.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& scratch = vl::fuzz::Scratch::get();
  const auto path = scratch.write("params.json", vl::fuzz::bytes(data, size));
  vl::fuzz::parse_or_input_error([&] {
    const vl::ParameterSet set = vl::ParameterSet::load(path);
    const auto saved = scratch.dir() / "saved.json";
    set.save(saved);
    try {
      vl::ParameterSet::load(saved);
    } catch (const vl::InputError&) {
      __builtin_trap();  // what we write we must read
    }
  });
  return 0;
}
