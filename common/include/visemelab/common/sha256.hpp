// SHA-256 digests (OpenSSL), as lower-case hex: how every output records its inputs and how
// stimuli are verified before a trial.
//   std::string h = vl::sha256_file("clip.mp4");   // throws InputError if unreadable
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace vl {
std::string sha256_hex(std::string_view bytes);
std::string sha256_file(const std::filesystem::path& path);
}  // namespace vl
