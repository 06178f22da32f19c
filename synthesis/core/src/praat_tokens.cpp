#include "praat_tokens.hpp"

#include <charconv>
#include <cmath>

#include "visemelab/common/error.hpp"

namespace vl::praat {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool starts_number(char c) { return is_digit(c) || c == '-' || c == '+' || c == '.'; }

const char* kind_name(TokenKind kind) {
  switch (kind) {
    case TokenKind::String: return "a string";
    case TokenKind::Number: return "a number";
    case TokenKind::Flag: return "<exists> or <absent>";
  }
  return "?";
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::String: return "the string \"" + t.text + "\"";
    case TokenKind::Number: return "the number " + t.text;
    case TokenKind::Flag: return "<" + t.text + ">";
  }
  return "?";
}

// The lexer: one pass over the text, tracking the line.
class Lexer {
 public:
  Lexer(std::string_view text, const TokenReader& reader) : text_(text), reader_(reader) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (is_space(c)) advance();
      else if (c == '!') skip_comment();
      else if (c == '[') skip_index();
      else if (c == '"') tokens.push_back(quoted());
      else if (c == '<') tokens.push_back(flag());
      else if (starts_number(c)) tokens.push_back(number());
      else if (is_letter(c)) skip_label();
      else reader_.fail(line_, "unexpected character '" + std::string(1, c) + "'");
    }
    return tokens;
  }

 private:
  void advance() {
    if (text_[i_] == '\n') ++line_;
    ++i_;
  }
  void skip_comment() {
    while (i_ < text_.size() && text_[i_] != '\n') ++i_;
  }
  // `[1]` or `[]` after a label (long form: `item [1]:`, `intervals [3]:`).
  void skip_index() {
    const int start = line_;
    while (i_ < text_.size() && text_[i_] != ']' && text_[i_] != '\n') ++i_;
    if (i_ == text_.size() || text_[i_] != ']') reader_.fail(start, "'[' without ']'");
    ++i_;
  }
  // A label: words (letters, digits, '_', blanks, [index]) ending in '=', ':' or '?'. Requiring
  // the ending keeps stray text after a value an error instead of something silently skipped.
  void skip_label() {
    const std::size_t start = i_;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '=' || c == ':' || c == '?') {
        ++i_;
        return;
      }
      if (c == '[') skip_index();
      else if (is_letter(c) || is_digit(c) || c == '_' || c == ' ' || c == '\t') ++i_;
      else break;
    }
    std::string word(text_.substr(start, i_ - start));
    while (!word.empty() && (word.back() == ' ' || word.back() == '\t')) word.pop_back();
    reader_.fail(line_, "unexpected text '" + word + "' (not a number, a quoted string or a label ending in '=', ':' or '?')");
  }
  Token quoted() {
    Token t{TokenKind::String, {}, line_};
    ++i_;  // opening quote
    while (true) {
      if (i_ == text_.size()) reader_.fail(t.line, "string without its closing '\"'");
      if (text_[i_] == '"') {
        if (i_ + 1 < text_.size() && text_[i_ + 1] == '"') {  // "" is one quote inside a string
          t.text += '"';
          i_ += 2;
          continue;
        }
        ++i_;
        return t;
      }
      t.text += text_[i_];
      advance();
    }
  }
  Token flag() {
    Token t{TokenKind::Flag, {}, line_};
    ++i_;
    while (i_ < text_.size() && text_[i_] != '>' && text_[i_] != '\n') t.text += text_[i_++];
    if (i_ == text_.size() || text_[i_] != '>') reader_.fail(t.line, "'<' without '>'");
    ++i_;
    return t;
  }
  // The whole blank-delimited word, so that trailing junk ("0.5x") is part of it and refused.
  Token number() {
    Token t{TokenKind::Number, {}, line_};
    while (i_ < text_.size() && !is_space(text_[i_]) && text_[i_] != '!') t.text += text_[i_++];
    return t;
  }

  std::string_view text_;
  const TokenReader& reader_;
  std::size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

TokenReader::TokenReader(std::string_view utf8, std::string source) : source_(std::move(source)) {
  Lexer lexer(utf8, *this);
  tokens_ = lexer.run();
  if (!tokens_.empty()) last_line_ = tokens_.back().line;
}

int TokenReader::line() const { return at_end() ? last_line_ : tokens_[pos_].line; }

void TokenReader::fail(int line, const std::string& problem) const {
  throw InputError(SourceLocation{source_, line}, problem);
}

const Token& TokenReader::take(TokenKind kind, const std::string& what) {
  if (at_end()) fail(last_line_, "the file ends where " + what + " (" + kind_name(kind) + ") was expected");
  const Token& t = tokens_[pos_];
  if (t.kind != kind) fail(t.line, "expected " + what + " (" + kind_name(kind) + "), found " + describe(t));
  ++pos_;
  return t;
}

std::string TokenReader::string(const std::string& what) { return take(TokenKind::String, what).text; }

double TokenReader::number(const std::string& what) {
  const Token& t = take(TokenKind::Number, what);
  std::string_view s = t.text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);  // from_chars takes no '+'
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value))
    fail(t.line, what + ": '" + t.text + "' is not a finite number");
  return value;
}

std::size_t TokenReader::count(const std::string& what) {
  const Token& t = take(TokenKind::Number, what);
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
  if (ec != std::errc() || end != t.text.data() + t.text.size())
    fail(t.line, what + ": '" + t.text + "' is not a whole number >= 0");
  return value;
}

bool TokenReader::flag(const std::string& what) {
  const Token& t = take(TokenKind::Flag, what);
  if (t.text == "exists") return true;
  if (t.text == "absent") return false;
  fail(t.line, what + ": <" + t.text + "> is neither <exists> nor <absent>");
}

}  // namespace vl::praat
