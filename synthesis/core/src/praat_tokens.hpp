// Praat's text serialisation of an object, read as a sequence of tokens.
//
// Praat writes an object's fields in a fixed order, in one of two layouts: the long text form
// labels every value (`xmin = 0.1`, `tiers? <exists>`, `intervals [2]:`) and the short text form
// writes the same values bare, one per line. Both give the same tokens once the labels are
// dropped, so one token reader serves both (and the chronological TextGrid form too):
//   - strings in double quotes; a doubled quote inside is one quote; they may span lines;
//   - numbers (strict: the whole word must be a finite number; "0.5x" is an error);
//   - flags in angle brackets, `<exists>` / `<absent>`;
//   - skipped: labels (words ending in '=', ':' or '?', with optional `[index]`), `!` comments
//     to the end of the line, white space. Any other text is an error naming its line.
//
//   vl::praat::TokenReader in(utf8_text, "stew.TextGrid");
//   std::string cls = in.string("the tier class");   // throws "stew.TextGrid:9: ..." if not a string
//   double xmin_s = in.number("xmin of tier 1");
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vl::praat {

enum class TokenKind { String, Number, Flag };

struct Token {
  TokenKind kind = TokenKind::String;
  std::string text;  ///< unquoted string, the number as written, or the flag without brackets
  int line = 0;
};

/// Splits the whole text into tokens at construction (lexical errors throw InputError there),
/// then hands them out in order; each accessor names what it expected in its error message.
class TokenReader {
 public:
  TokenReader(std::string_view utf8, std::string source);

  bool at_end() const { return pos_ == tokens_.size(); }
  /// Line of the next token (that of the last token once at the end).
  int line() const;
  /// Kind of the next token; call only when !at_end().
  TokenKind peek_kind() const { return tokens_[pos_].kind; }

  std::string string(const std::string& what);
  double number(const std::string& what);
  /// A whole number >= 0 (counts, tier numbers).
  std::size_t count(const std::string& what);
  /// `<exists>` gives true, `<absent>` false.
  bool flag(const std::string& what);

  [[noreturn]] void fail(int line, const std::string& problem) const;
  const std::string& source() const { return source_; }

 private:
  const Token& take(TokenKind kind, const std::string& what);

  std::string source_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int last_line_ = 1;
};

}  // namespace vl::praat
