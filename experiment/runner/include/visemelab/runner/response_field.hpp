// The typed-response field of the response screen: what the participant's keys do to the text.
//
// Letters (a-z, A-Z) and the apostrophe (straight, or curly U+2018/U+2019 stored straight:
// "don't") are echoed as typed; Backspace deletes the last one;
// anything else (digits, punctuation, non-ASCII) is ignored, so a stray key cannot make an
// entry that the lexicon could never accept. The entry is judged on Enter by judge_response().
//   vl::runner::ResponseField f;
//   f.type(U'B'); f.type(U'x'); f.backspace(); f.type(U'i'); f.type(U'n');   // "Bin"
//   vl::runner::Judgement j = vl::runner::judge_response(f.text(), vl::Lexicon::bundled());
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "visemelab/runner/window.hpp"

namespace vl {
class Lexicon;
}

namespace vl::runner {

class ResponseField {
 public:
  explicit ResponseField(std::size_t max_chars = 24) : max_chars_(max_chars) {}
  /// Appends an accepted character; returns false (and changes nothing) otherwise.
  bool type(char32_t codepoint);
  /// Deletes the last character; false if the field was empty.
  bool backspace();
  void clear() { text_.clear(); }
  const std::string& text() const { return text_; }
  bool empty() const { return text_.empty(); }

 private:
  std::size_t max_chars_;
  std::string text_;
};

struct Judgement {
  enum class Verdict { accepted, refused, empty };
  Verdict verdict = Verdict::empty;
  std::string word;      ///< normalised (lower-case) form when accepted
  std::string message;   ///< shown to the participant when refused
};

/// A trial's two response times, from the end of the silent clip (docs/formats.md §7).
/// The response starts with the first key that edits or tries to edit the field: a character
/// (echoed or not) or Backspace. Enter does not start it (on an empty field Enter does nothing
/// at all), nor does Escape.
struct ResponseTimes {
  std::optional<double> first_key_s;   ///< the first character or Backspace
  std::optional<double> enter_s;       ///< the Enter whose entry was accepted (set by the caller)
  void key(KeyInput::Kind kind, double rt_s) {
    if (!first_key_s && (kind == KeyInput::Kind::character || kind == KeyInput::Kind::backspace)) first_key_s = rt_s;
  }
};

/// Accepted if the lexicon holds the entry after Lexicon::normalise() (case, surrounding space
/// and curly apostrophes do not matter; the same normalisation scores it later); an empty entry is neither
/// accepted nor refused (Enter on an empty field does nothing).
Judgement judge_response(const std::string& entry, const Lexicon& lexicon);

}  // namespace vl::runner
