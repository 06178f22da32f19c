#include "visemelab/runner/response_field.hpp"

#include "visemelab/wordlists/lexicon.hpp"

namespace vl::runner {

bool ResponseField::type(char32_t c) {
  // A curly apostrophe (what some keyboard layouts and input methods send for ') is stored as
  // the ASCII one, as Lexicon::normalise() would make it: the field holds one byte per key.
  if (c == U'\u2019' || c == U'\u2018') c = U'\'';
  const bool letter = (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z');
  if ((!letter && c != U'\'') || text_.size() >= max_chars_) return false;
  text_.push_back(static_cast<char>(c));
  return true;
}

bool ResponseField::backspace() {
  if (text_.empty()) return false;
  text_.pop_back();
  return true;
}

Judgement judge_response(const std::string& entry, const Lexicon& lexicon) {
  Judgement j;
  const std::string key = Lexicon::normalise(entry);
  if (key.empty()) return j;
  if (lexicon.contains(key)) {
    j.verdict = Judgement::Verdict::accepted;
    j.word = key;
  } else {
    j.verdict = Judgement::Verdict::refused;
    j.message = "\"" + entry + "\" is not in the word list. Please type a real word.";
  }
  return j;
}

}  // namespace vl::runner
