// H.264 MP4 clips with the speech as a second (AAC) stream, written with FFmpeg's libraries.
//
// Video: libx264, yuv420p (BT.601, limited range, tagged so), no B-frames and every packet's
// duration set, so that readers see exactly the frames given at exactly 1/fps each
// (docs/architecture.md, Pitfalls). Audio: 16-bit mono PCM encoded to AAC (MP4 takes no PCM from this muxer),
// interleaved with the video by time. The file is written to a temporary beside the target and
// renamed by finish() (vl::commit_file): a crash never leaves a half clip.
//
//   vl::media::VideoSettings vs;  vs.width_px = 640; vs.height_px = 480; vs.fps = 30;
//   vl::media::VideoWriter out("clip.mp4", vs, speech.samples, speech.sample_rate_hz);
//   for (const vl::media::RgbFrameView& f : frames) out.add_frame(f);
//   out.finish();                                          // without it, no file
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "visemelab/media/rgb_frame.hpp"

namespace vl::media {

struct VideoSettings {
  int width_px = 640;
  int height_px = 480;
  double fps = 30.0;
  std::string x264_preset = "veryfast";  ///< ~380 frames/s at 640x480 on 2 cores (docs/architecture.md, Pitfalls)
  int crf = 18;                          ///< visually lossless: decoded frames within ~2/255 of the PNGs
  int audio_bitrate = 64000;             ///< AAC, bits/s
  int threads = 1;                       ///< x264 threads; the clip pipeline keeps the other core drawing
};

class VideoWriter {
 public:
  /// Opens the encoders and the temporary file. `audio` (mono, `sample_rate_hz`) may be empty:
  /// then the clip has no audio stream.
  VideoWriter(const std::filesystem::path& path, const VideoSettings& settings,
              std::span<const std::int16_t> audio, int sample_rate_hz);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes the next frame (shown for 1/fps); the size must be the settings'.
  void add_frame(const RgbFrameView& frame);
  /// Encodes the rest of the audio, flushes, writes the trailer and commits the file.
  void finish();
  std::int64_t frames_written() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace vl::media
