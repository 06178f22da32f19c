// UTF-8 validation (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF) and
// UTF-16 decoding (RFC 2781: surrogate pairs) into UTF-8.
#include "text_decoding.hpp"

#include "visemelab/common/error.hpp"

namespace vl {
namespace {

constexpr char32_t kMaxCodePoint = 0x10FFFF;
bool is_surrogate(char32_t c) { return c >= 0xD800 && c <= 0xDFFF; }

void append_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

std::string hex_byte(unsigned char b) {
  static const char* digits = "0123456789ABCDEF";
  return std::string("0x") + digits[b >> 4] + digits[b & 0xF];
}

// Checks that `text` is UTF-8; `line` counts newlines for the message.
void validate_utf8(std::string_view text, const std::string& source) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead == '\n') ++line;
    if (lead == 0)
      throw InputError(SourceLocation{source, line},
                       "NUL byte in text without a byte-order mark (UTF-16 that lost its mark? save it again from "
                       "Praat, or convert it to UTF-8)");
    if (lead < 0x80) {
      ++i;
      continue;
    }
    // Sequence length and the smallest code point it may encode (anything less is overlong).
    std::size_t length = 0;
    char32_t c = 0, min = 0;
    if ((lead & 0xE0) == 0xC0) length = 2, c = lead & 0x1F, min = 0x80;
    else if ((lead & 0xF0) == 0xE0) length = 3, c = lead & 0x0F, min = 0x800;
    else if ((lead & 0xF8) == 0xF0) length = 4, c = lead & 0x07, min = 0x10000;
    bool ok = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; ok && k < length; ++k) {
      const auto cont = static_cast<unsigned char>(text[i + k]);
      ok = (cont & 0xC0) == 0x80;
      c = (c << 6) | (cont & 0x3F);
    }
    if (!ok || c < min || c > kMaxCodePoint || is_surrogate(c))
      throw InputError(SourceLocation{source, line},
                       "not valid UTF-8 (byte " + hex_byte(lead) + " at offset " + std::to_string(i) +
                           "); save the file as UTF-8 or UTF-16 with a byte-order mark");
    i += length;
  }
}

std::string decode_utf16(std::string_view bytes, bool big_endian, const std::string& source) {
  int line = 1;
  if (bytes.size() % 2 != 0)
    throw InputError(source, "UTF-16 text with an odd number of bytes (" + std::to_string(bytes.size()) + "): truncated?");
  auto unit = [&](std::size_t i) {
    const auto a = static_cast<unsigned char>(bytes[i]), b = static_cast<unsigned char>(bytes[i + 1]);
    return static_cast<char32_t>(big_endian ? (a << 8) | b : (b << 8) | a);
  };
  std::string out;
  out.reserve(bytes.size() / 2);
  for (std::size_t i = 0; i < bytes.size(); i += 2) {
    char32_t c = unit(i);
    if (c >= 0xD800 && c <= 0xDBFF) {  // high surrogate: a low one must follow
      const char32_t low = i + 2 < bytes.size() ? unit(i + 2) : 0;
      if (!(low >= 0xDC00 && low <= 0xDFFF))
        throw InputError(SourceLocation{source, line}, "UTF-16 high surrogate without its low surrogate");
      c = 0x10000 + ((c - 0xD800) << 10) + (low - 0xDC00);
      i += 2;
    } else if (is_surrogate(c)) {
      throw InputError(SourceLocation{source, line}, "UTF-16 low surrogate without its high surrogate");
    }
    if (c == U'\n') ++line;
    append_utf8(out, c);
  }
  return out;
}

bool starts_with(std::string_view bytes, std::string_view prefix) { return bytes.substr(0, prefix.size()) == prefix; }

}  // namespace

const char* encoding_name(TextEncoding encoding) {
  switch (encoding) {
    case TextEncoding::Utf8: return "UTF-8";
    case TextEncoding::Utf8WithBom: return "UTF-8 with BOM";
    case TextEncoding::Utf16BigEndian: return "UTF-16BE";
    case TextEncoding::Utf16LittleEndian: return "UTF-16LE";
  }
  return "?";
}

DecodedText decode_text(std::string_view bytes, const std::string& source) {
  if (starts_with(bytes, "\xFE\xFF")) return {decode_utf16(bytes.substr(2), true, source), TextEncoding::Utf16BigEndian};
  if (starts_with(bytes, "\xFF\xFE")) return {decode_utf16(bytes.substr(2), false, source), TextEncoding::Utf16LittleEndian};
  DecodedText out;
  if (starts_with(bytes, "\xEF\xBB\xBF")) {
    bytes.remove_prefix(3);
    out.encoding = TextEncoding::Utf8WithBom;
  }
  validate_utf8(bytes, source);
  out.utf8 = std::string(bytes);
  return out;
}

}  // namespace vl
