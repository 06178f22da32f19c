// Test helper: 16-bit PCM mono WAV bytes for given samples (for the header and reader tests).
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace vl::align::test {

inline void put16(std::string& b, std::uint16_t v) {
  b += static_cast<char>(v & 0xff);
  b += static_cast<char>(v >> 8);
}
inline void put32(std::string& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b += static_cast<char>((v >> (8 * i)) & 0xff);
}

/// A canonical 44-byte-header WAV file.
inline std::string wav_bytes(const std::vector<float>& samples, int rate_hz, int channels = 1) {
  std::string data;
  for (float x : samples) put16(data, static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(x * 32767.0f))));
  std::string b = "RIFF";
  put32(b, static_cast<std::uint32_t>(36 + data.size()));
  b += "WAVEfmt ";
  put32(b, 16);
  put16(b, 1);
  put16(b, static_cast<std::uint16_t>(channels));
  put32(b, static_cast<std::uint32_t>(rate_hz));
  put32(b, static_cast<std::uint32_t>(rate_hz * 2 * channels));
  put16(b, static_cast<std::uint16_t>(2 * channels));
  put16(b, 16);
  b += "data";
  put32(b, static_cast<std::uint32_t>(data.size()));
  return b + data;
}

inline std::vector<float> tone(double hz, double seconds, int rate_hz, float amplitude = 0.5f) {
  std::vector<float> v(static_cast<std::size_t>(seconds * rate_hz));
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = amplitude * static_cast<float>(std::sin(2.0 * 3.14159265358979 * hz * static_cast<double>(i) / rate_hz));
  return v;
}

}  // namespace vl::align::test
