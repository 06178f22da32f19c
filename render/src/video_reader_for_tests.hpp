// Decodes an MP4 back with FFmpeg for the tests: every video frame as RGB (BT.601, the matrix
// the writer tags) and the audio stream's presence and length.
#pragma once
#include <filesystem>
#include <vector>

#include "visemelab/render/image.hpp"

namespace vl::render::testing {

struct DecodedClip {
  std::vector<Image> frames;
  double video_fps = 0.0;           ///< the stream's average frame rate
  bool has_audio = false;
  std::string audio_codec;
  double audio_duration_s = 0.0;    ///< decoded samples / rate
  std::vector<double> frame_pts_s;  ///< presentation time of each decoded frame
};

DecodedClip decode_clip(const std::filesystem::path& path);

}  // namespace vl::render::testing
