#include "visemelab/alignment/recording.hpp"

#include <sndfile.h>

#include <cstdint>
#include <fstream>
#include <iterator>

#include "visemelab/common/error.hpp"

namespace vl::align {
namespace {

// The RIFF header fields are little-endian (Microsoft's RIFF/WAVE specification, 1991).
std::uint32_t le32(const std::string& b, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 3])) << 24;
}
std::uint16_t le16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) |
                                    static_cast<unsigned char>(b[at + 1]) << 8);
}

constexpr std::uint16_t kFormatPcm = 1;
constexpr std::uint16_t kFormatFloat = 3;
constexpr std::uint16_t kFormatExtensible = 0xFFFE;

}  // namespace

void check_wav_header(const std::string& b, const std::string& source) {
  if (b.size() < 12) throw InputError(source, "RIFF header: the file is " + std::to_string(b.size()) +
                                                  " bytes, shorter than the 12-byte RIFF header");
  if (b.compare(0, 4, "RIFF") != 0) throw InputError(source, "RIFF header: chunk id is not 'RIFF' (not a WAV file)");
  if (b.compare(8, 4, "WAVE") != 0) throw InputError(source, "RIFF header: form type is not 'WAVE'");
  bool have_fmt = false;
  std::size_t at = 12;
  while (at + 8 <= b.size()) {
    const std::string id = b.substr(at, 4);
    const std::uint32_t size = le32(b, at + 4);
    if (id == "fmt ") {
      if (size < 16 || at + 8 + 16 > b.size())
        throw InputError(source, "fmt chunk: size is " + std::to_string(size) + " bytes (at least 16 needed)");
      const std::size_t f = at + 8;
      const std::uint16_t format = le16(b, f), channels = le16(b, f + 2), bits = le16(b, f + 14);
      const std::uint32_t rate = le32(b, f + 4), byte_rate = le32(b, f + 8);
      const std::uint16_t block_align = le16(b, f + 12);
      if (format != kFormatPcm && format != kFormatFloat && format != kFormatExtensible)
        throw InputError(source, "fmt chunk: audio_format is " + std::to_string(format) +
                                     " (1 = PCM or 3 = float expected)");
      if (channels == 0) throw InputError(source, "fmt chunk: channels is 0");
      if (rate < 8000 || rate > 192000)
        throw InputError(source, "fmt chunk: sample_rate is " + std::to_string(rate) + " Hz (8000 to 192000 expected)");
      if (bits != 8 && bits != 16 && bits != 24 && bits != 32 && bits != 64)
        throw InputError(source, "fmt chunk: bits_per_sample is " + std::to_string(bits));
      if (block_align != channels * (bits / 8))
        throw InputError(source, "fmt chunk: block_align is " + std::to_string(block_align) + ", but channels x bytes " +
                                     "per sample is " + std::to_string(channels * (bits / 8)));
      if (byte_rate != rate * block_align)
        throw InputError(source, "fmt chunk: byte_rate is " + std::to_string(byte_rate) + ", but sample_rate x " +
                                     "block_align is " + std::to_string(rate * block_align));
      have_fmt = true;
    } else if (id == "data") {
      if (!have_fmt) throw InputError(source, "data chunk: comes before the fmt chunk");
      return;
    }
    // Chunks are padded to an even length. In size_t: a size near 4 GiB must not wrap to a
    // step of 0 (fuzz/corpus/wav_header/chunk-size-wraps.wav looped forever).
    at += 8 + static_cast<std::size_t>(size) + (size & 1u);
  }
  throw InputError(source, have_fmt ? "data chunk: missing (no samples)" : "fmt chunk: missing");
}

Recording read_recording(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(source, "cannot open (missing or unreadable)");
  std::string header(4096, '\0');
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  header.resize(static_cast<std::size_t>(in.gcount()));
  check_wav_header(header, source);

  SF_INFO info{};
  SNDFILE* f = sf_open(source.c_str(), SFM_READ, &info);
  if (!f) throw InputError(source, std::string("libsndfile cannot read it: ") + sf_strerror(nullptr));
  Recording r;
  r.source = source;
  r.sample_rate_hz = info.samplerate;
  std::vector<float> interleaved(static_cast<std::size_t>(info.frames) * static_cast<std::size_t>(info.channels));
  const sf_count_t got = sf_readf_float(f, interleaved.data(), info.frames);
  sf_close(f);
  if (got != info.frames)
    throw InputError(source, "data chunk: holds " + std::to_string(got) + " of the " + std::to_string(info.frames) +
                                 " frames its size announces (truncated file)");
  r.samples.resize(static_cast<std::size_t>(got));
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    float sum = 0.0f;
    for (int c = 0; c < info.channels; ++c) sum += interleaved[i * static_cast<std::size_t>(info.channels) + static_cast<std::size_t>(c)];
    r.samples[i] = sum / static_cast<float>(info.channels);
  }
  if (r.samples.empty()) throw InputError(source, "data chunk: no samples");
  return r;
}

}  // namespace vl::align
