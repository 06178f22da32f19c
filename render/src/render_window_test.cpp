// The same drawing path in a GLFW window: HeadRenderer draws the stand-in head into a window's
// default framebuffer and the picture matches the offscreen one. Starts its own Xvfb when
// DISPLAY is not set (skips if Xvfb is not installed).
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "test_meshes.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"

extern char** environ;

namespace vl::render {
namespace {

class Xvfb {
 public:
  Xvfb() {
    if (std::getenv("DISPLAY") != nullptr) return;
    const char* exe = "/usr/bin/Xvfb";
    if (!std::filesystem::exists(exe)) return;
    int number = 90 + ::getpid() % 500;
    while (std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(number))) ++number;  // a free one
    const std::string display = ":" + std::to_string(number);
    char* argv[] = {const_cast<char*>(exe), const_cast<char*>(display.c_str()), const_cast<char*>("-screen"),
                    const_cast<char*>("0"), const_cast<char*>("640x480x24"), const_cast<char*>("-nolisten"),
                    const_cast<char*>("tcp"), nullptr};
    if (posix_spawn(&pid_, exe, nullptr, nullptr, argv, environ) != 0) return;
    const std::string socket = "/tmp/.X11-unix/X" + display.substr(1);
    for (int i = 0; i < 100 && !std::filesystem::exists(socket); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::setenv("DISPLAY", display.c_str(), 1);
  }
  ~Xvfb() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  bool available() const { return std::getenv("DISPLAY") != nullptr; }

 private:
  pid_t pid_ = -1;
};

TEST(RenderWindow, WindowShowsTheSamePictureAsOffscreen) {
  Xvfb xvfb;
  if (!xvfb.available()) GTEST_SKIP() << "no DISPLAY and no Xvfb";
  const int w = 320, h = 240;
  const head::HeadMesh mesh = testing::sphere_head();
  const Camera camera = make_camera(View::Front, testing::sphere_head_landmarks(), double(w) / h);
  Image windowed, offscreen;
  {
    WindowContext window(w, h, "visemelab render test", false);
    HeadRenderer renderer(mesh);
    int fw = 0, fh = 0;
    window.framebuffer_size(fw, fh);
    ASSERT_EQ(fw, w);
    ASSERT_EQ(fh, h);
    window.bind_default_framebuffer();
    renderer.draw(camera, fw, fh);
    windowed = window.read_back_buffer();
    window.swap_buffers();
  }
  {
    OffscreenContext context;
    HeadRenderer renderer(mesh);
    FrameTarget target(w, h);
    target.bind();
    renderer.draw(camera, w, h);
    offscreen = target.read();
  }
  ASSERT_EQ(windowed.width_px, w);
  // Same pixels but for the edges (the window may resolve its samples differently).
  EXPECT_LT(mean_abs_difference(windowed, offscreen), 1.5);
  const std::uint8_t* centre = windowed.pixel(w / 2, h / 3);
  EXPECT_GT(centre[0], centre[2]) << "skin, not background, in the middle of the window";
}

}  // namespace
}  // namespace vl::render
