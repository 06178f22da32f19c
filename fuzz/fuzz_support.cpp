#include "fuzz_support.hpp"

#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace vl::fuzz {

Scratch& Scratch::get() {
  static Scratch scratch;
  return scratch;
}

Scratch::Scratch() {
  std::error_code ec;
  const std::filesystem::path base =
      std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
  dir_ = base / ("visemelab-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir_);
}

Scratch::~Scratch() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

void Scratch::clear() const {
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) std::filesystem::remove_all(entry.path());
}

std::filesystem::path Scratch::write(const std::string& name, std::string_view content) const {
  const std::filesystem::path path = dir_ / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw std::runtime_error("fuzz scratch: cannot write " + path.string());
  return path;
}

std::vector<std::string_view> split_parts(std::string_view input, std::size_t parts) {
  constexpr std::string_view kSeparator = "\n=====\n";
  std::vector<std::string_view> out;
  while (out.size() + 1 < parts) {
    const std::size_t at = input.find(kSeparator);
    if (at == std::string_view::npos) break;
    out.push_back(input.substr(0, at + 1));  // keep the piece's last newline
    input.remove_prefix(at + kSeparator.size());
  }
  out.push_back(input);
  out.resize(parts);
  return out;
}

}  // namespace vl::fuzz
