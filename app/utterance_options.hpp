// The utterance of the commands that synthesise (`tracks`, `render`):
// `--text WORD | --segments FILE`.
//
// Header-only on purpose: only commands that already need vl_synthesis and vl_speech include
// it, so a partial build (VISEMELAB_PARTS) without those libraries never compiles it.
//
//   vl::cli::UtteranceOptions utt;
//   utt.add_to(cmd, "A word: espeak-ng speech ...", "Segments file ...");
//   ...
//   const vl::cli::Utterance u = utt.load("tracks");   // throws InputError if neither is given
#pragma once
#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>

#include "visemelab/common/error.hpp"
#include "visemelab/speech/speech.hpp"
#include "visemelab/synthesis/segments.hpp"

namespace vl::cli {

/// What a command speaks: the word, its segments, and espeak-ng's speech when it came from text.
struct Utterance {
  std::string word;                ///< the --text word, or the segments file's stem
  Segments segments;
  std::optional<Speech> speech;    ///< empty for --segments (no audio of its own)
};

/// The mutually exclusive `--text WORD` / `--segments FILE` pair.
struct UtteranceOptions {
  std::string text;
  std::string segments_path;

  void add_to(CLI::App& cmd, const std::string& text_help, const std::string& segments_help) {
    auto* t = cmd.add_option("--text", text, text_help);
    auto* s = cmd.add_option("--segments", segments_path, segments_help);
    t->excludes(s);
  }

  /// Synthesises the word (espeak-ng, aligned to the bundled lexicon) or reads the segments
  /// file (CSV or TextGrid; errors name its line). `command` names the caller in the message
  /// given when neither option is set.
  Utterance load(const std::string& command) const {
    if (text.empty() && segments_path.empty()) throw InputError(command, "give --text WORD or --segments FILE");
    Utterance u;
    if (!text.empty()) {
      u.word = text;
      u.speech = synthesize_word(text, &Lexicon::bundled());
      u.segments = to_segments(*u.speech);
    } else {
      u.word = std::filesystem::path(segments_path).stem().string();
      u.segments = read_segments(segments_path);
    }
    return u;
  }
};

}  // namespace vl::cli
