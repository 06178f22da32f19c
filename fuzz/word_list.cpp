// Fuzz target: word lists (docs/formats.md, "Word lists") through load_word_list, as
// `visemelab plan --words` and `stimuli --words` read them.
#include "fuzz_support.hpp"
#include "visemelab/wordlists/word_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vl::fuzz::Scratch::get().write("words.txt", vl::fuzz::bytes(data, size));
  vl::fuzz::parse_or_input_error([&] { vl::load_word_list(path); });
  return 0;
}
