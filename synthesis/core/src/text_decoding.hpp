// Decoding of the text encodings a TextGrid arrives in, to UTF-8.
//
// Praat writes ASCII-only TextGrids as plain bytes and switches to UTF-16 with a byte-order mark
// as soon as one label is not ASCII (Praat 6.3 writes big-endian; converters and Windows tools
// write little-endian); editors add a UTF-8 byte-order mark or not. The byte-order mark decides;
// without one the text must be valid UTF-8. Lines are counted on U+000A, so a line number in the
// decoded text is the line a user sees in an editor.
//
//   vl::DecodedText t = vl::decode_text(read_file("stew.TextGrid"), "stew.TextGrid");
//   // t.utf8 has no byte-order mark; t.encoding says what the file was
#pragma once
#include <string>
#include <string_view>

namespace vl {

enum class TextEncoding { Utf8, Utf8WithBom, Utf16BigEndian, Utf16LittleEndian };

/// "UTF-8", "UTF-8 with BOM", "UTF-16BE", "UTF-16LE".
const char* encoding_name(TextEncoding encoding);

struct DecodedText {
  std::string utf8;  ///< without the byte-order mark
  TextEncoding encoding = TextEncoding::Utf8;
};

/// Throws InputError("<source>:<line>", ...) for invalid UTF-8, an odd number of UTF-16 bytes,
/// an unpaired UTF-16 surrogate, or NUL bytes in text without a byte-order mark (UTF-16 whose
/// mark was lost).
DecodedText decode_text(std::string_view bytes, const std::string& source);

}  // namespace vl
