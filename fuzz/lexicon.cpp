// Fuzz target: the lexicon file (docs/formats.md, "Lexicon") through Lexicon::load, with the
// lookups the runner and the scoring make on a loaded lexicon.
#include "fuzz_support.hpp"
#include "visemelab/wordlists/lexicon.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vl::fuzz::Scratch::get().write("lexicon.tsv", vl::fuzz::bytes(data, size));
  vl::fuzz::parse_or_input_error([&] {
    const vl::Lexicon lex = vl::Lexicon::load(path);
    for (const std::string& word : lex.words())
      if (!lex.contains(word) || lex.pronunciation(word) == nullptr) __builtin_trap();
  });
  return 0;
}
