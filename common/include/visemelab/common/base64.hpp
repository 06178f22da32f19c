// Base64 (RFC 4648, standard alphabet, '=' padding, no line breaks) through OpenSSL's
// EVP_EncodeBlock: how the HTML reports embed their PNGs as data URIs.
//   std::string uri = "data:image/png;base64," + vl::base64_encode(vl::read_file("bubbles.png"));
#pragma once
#include <string>
#include <string_view>

namespace vl {
std::string base64_encode(std::string_view bytes);
}  // namespace vl
