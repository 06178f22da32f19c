// `--words LIST` of the batch forms (`tracks --words LIST -o DIR`, `phonemes --words LIST`):
// the words of a list file, every one in the lexicon. One process then synthesises them all
// through the one espeak-ng instance, instead of one process (and one espeak-ng start-up) per word.
//
// A batch takes lexicon words only: a list is meant for stimuli and experiments, so a word
// outside the lexicon is almost always a typo and is reported with the list's file and line
// before anything is synthesised. A single word outside the lexicon still goes through
// espeak-ng letter-to-sound with `--text WORD` / `phonemes WORD`.
// Header-only: included only by commands that already need vl_speech (and so vl_wordlists).
//
//   for (const auto& [word, line] : vl::cli::load_lexicon_words(o->words_path, vl::Lexicon::bundled())) ...
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/common/error.hpp"
#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/word_list.hpp"

namespace vl::cli {

inline std::vector<ListedWord> load_lexicon_words(const std::filesystem::path& list, const Lexicon& lexicon) {
  std::vector<ListedWord> words = load_listed_words(list);  // InputError names file and line
  for (const auto& w : words)
    if (!lexicon.contains(w.word))
      throw InputError(SourceLocation{list.string(), w.line},
                       "'" + w.word + "' is not in the lexicon (" + lexicon.path().string() +
                           "); a batch takes lexicon words only (give a word outside it alone, with espeak-ng "
                           "letter-to-sound)");
  return words;
}

}  // namespace vl::cli
