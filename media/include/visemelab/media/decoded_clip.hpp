// A clip decoded completely into memory: the runner decodes every clip before it is shown, so
// that decoding can never make a presentation drop frames; the stimulus generator decodes the
// natural talker's recordings to verify them.
//
// Video becomes tightly packed RGB24 frames at the clip's native rate (from the stream's
// average frame rate); audio, when asked for, becomes interleaved float PCM resampled by
// libswresample to the rate and channel count of the audio output.
//   vl::media::AudioFormat fmt{22050, 1};
//   vl::media::DecodedClip c = vl::media::decode_clip("stimuli/bin/synth.mp4", &fmt);
//   c.frames.size();  c.fps;  c.audio.size() / fmt.channels;   // samples per channel
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/media/rgb_frame.hpp"

namespace vl::media {

struct AudioFormat {
  int sample_rate_hz = 0;
  int channels = 0;
};

struct DecodedClip {
  std::filesystem::path path;
  int width = 0;
  int height = 0;
  double fps = 0;                                ///< native frame rate of the video stream
  std::vector<std::vector<std::uint8_t>> frames; ///< RGB24, width*height*3 bytes each
  std::vector<double> frame_pts_s;               ///< presentation time of each frame (stream time base)
  AudioFormat audio_format;                      ///< of `audio` (zero if not decoded)
  std::vector<float> audio;                      ///< interleaved PCM in [-1, 1]
  double audio_source_duration_s = 0;            ///< audio length before resampling
  std::string audio_codec;                       ///< FFmpeg's name of the audio codec ("aac"), if decoded

  double video_duration_s() const { return fps > 0 ? frames.size() / fps : 0.0; }
  std::size_t audio_frames() const {
    return audio_format.channels ? audio.size() / audio_format.channels : 0;
  }
  RgbFrameView frame(std::size_t i) const { return {frames[i].data(), width, height}; }
};

/// Decodes all video frames, and the first audio stream converted to `audio_out` when it is
/// not null. Throws InputError naming the file if it cannot be opened, has no video stream
/// (or no audio stream when audio is asked for), or fails to decode.
DecodedClip decode_clip(const std::filesystem::path& path, const AudioFormat* audio_out);

/// Decodes only the first audio stream of any file FFmpeg reads (a manifest's separate
/// `audio` file), converted to `audio_out`. Throws InputError naming the file.
std::vector<float> decode_audio(const std::filesystem::path& path, const AudioFormat& audio_out);

}  // namespace vl::media
