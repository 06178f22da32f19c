#include "visemelab/test/clip_maker.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace vl::test {

void make_test_clip(const std::filesystem::path& out, const TestClip& c) {
  const std::string d = std::to_string(c.seconds);
  std::string cmd = "ffmpeg -y -loglevel error -f lavfi -i testsrc=size=" + std::to_string(c.width_px) + "x" +
                    std::to_string(c.height_px) + ":rate=" + std::to_string(c.fps) + ":duration=" + d;
  if (c.audio && !c.audio_wav.empty())
    cmd += " -i '" + c.audio_wav.string() + "' -af apad -t " + d;
  else if (c.audio)
    cmd += " -f lavfi -i sine=frequency=" + std::to_string(c.tone_hz) + ":sample_rate=22050:duration=" + d;
  cmd += " -c:v libx264 -preset ultrafast -bf 0 -pix_fmt yuv420p";
  if (c.audio) cmd += c.pcm_audio ? " -c:a pcm_s16le" : " -c:a aac -b:a 64k";
  cmd += c.audio ? " -shortest" : " -an";
  cmd += " '" + out.string() + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("ffmpeg failed: " + cmd);
}

}  // namespace vl::test
