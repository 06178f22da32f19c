#include "festival_entry.hpp"

#include <cctype>

namespace vl::wordlists_tools {

namespace {

/// A parsed s-expression: an atom (text, possibly a quoted string) or a list.
struct SExpr {
  bool is_list = false;
  std::string atom;
  std::vector<SExpr> items;
};

class SExprParser {
 public:
  SExprParser(std::string_view text, const SourceLocation& where) : text_(text), where_(where) {}

  SExpr parse_all() {
    SExpr e = parse();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected text after the entry");
    return e;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(where_, problem + " (column " + std::to_string(pos_ + 1) + ")");
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  SExpr parse() {
    skip_space();
    if (pos_ >= text_.size()) fail("unexpected end of line");
    SExpr e;
    const char c = text_[pos_];
    if (c == '(') {
      e.is_list = true;
      ++pos_;
      for (;;) {
        skip_space();
        if (pos_ >= text_.size()) fail("missing ')'");
        if (text_[pos_] == ')') { ++pos_; break; }
        e.items.push_back(parse());
      }
    } else if (c == ')') {
      fail("unexpected ')'");
    } else if (c == '"') {
      ++pos_;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) ++pos_;
        e.atom += text_[pos_++];
      }
      if (pos_ >= text_.size()) fail("unterminated string");
      ++pos_;
    } else {
      while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
             text_[pos_] != '(' && text_[pos_] != ')')
        e.atom += text_[pos_++];
    }
    return e;
  }

  std::string_view text_;
  SourceLocation where_;
  std::size_t pos_ = 0;
};

}  // namespace

FestivalEntry parse_festival_entry(std::string_view line, const SourceLocation& where) {
  const SExpr e = SExprParser(line, where).parse_all();
  if (!e.is_list || e.items.size() != 3 || e.items[0].is_list || !e.items[2].is_list)
    throw InputError(where, "expected (\"word\" pos (syllables...))");
  FestivalEntry out;
  out.word = e.items[0].atom;
  for (const SExpr& syl : e.items[2].items) {
    if (!syl.is_list || syl.items.size() != 2 || !syl.items[0].is_list || syl.items[1].is_list)
      throw InputError(where, "expected a syllable ((phones...) stress)");
    std::vector<std::string> phones;
    for (const SExpr& ph : syl.items[0].items) {
      if (ph.is_list) throw InputError(where, "a phone must be an atom");
      phones.push_back(ph.atom);
    }
    out.syllables.push_back(std::move(phones));
  }
  return out;
}

Phoneme arpabet_phone(const std::string& festival_phone, const SourceLocation& where) {
  const std::string name = festival_phone == "ax" ? "ah" : festival_phone;
  const auto p = phoneme_from_arpabet(name);
  if (!p || *p == Phoneme::SIL) throw InputError(where, "unknown phone '" + festival_phone + "'");
  return *p;
}

}  // namespace vl::wordlists_tools
