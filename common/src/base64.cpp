#include "visemelab/common/base64.hpp"

#include <openssl/evp.h>

namespace vl {

std::string base64_encode(std::string_view bytes) {
  // EVP_EncodeBlock writes 4 characters per started 3 bytes and a terminating NUL; it takes an
  // int length, so large inputs go in chunks of whole 3-byte groups (no padding in between).
  constexpr std::size_t kChunk = 3 * (1u << 20);
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const std::string_view part = bytes.substr(at, kChunk);
    std::string encoded((part.size() + 2) / 3 * 4 + 1, '\0');
    const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(encoded.data()),
                                  reinterpret_cast<const unsigned char*>(part.data()), static_cast<int>(part.size()));
    out.append(encoded.data(), static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace vl
