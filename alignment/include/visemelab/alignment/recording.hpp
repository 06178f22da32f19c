// A recording to align: mono samples and their rate, read from a WAV file.
//
// read_recording() checks the RIFF/WAVE header itself first, so that a broken file is refused
// with the field that is wrong (`rec.wav: fmt chunk: channels is 0`), then decodes the samples
// with libsndfile (PCM 8/16/24/32-bit or float). Several channels are averaged to one. Every
// problem is a vl::InputError naming the file (docs/formats.md, "Recordings to align").
//
//   vl::align::Recording r = vl::align::read_recording("stew.wav");
//   double length_s = r.duration_s();
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vl::align {

struct Recording {
  std::string source;          ///< the file, for messages
  std::vector<float> samples;  ///< mono, full scale = 1
  int sample_rate_hz = 0;
  double duration_s() const {
    return sample_rate_hz > 0 ? static_cast<double>(samples.size()) / sample_rate_hz : 0.0;
  }
};

/// Reads a RIFF WAV file; throws InputError naming the file and the header field at fault.
Recording read_recording(const std::filesystem::path& path);

/// The header check of read_recording() on a file's bytes (at least its header): throws
/// InputError(source, "<chunk>: <field> ...") unless they start a mono or multi-channel PCM or
/// float WAV file that libsndfile can decode.
void check_wav_header(const std::string& bytes, const std::string& source);

}  // namespace vl::align
