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

// Starts Xvfb unless DISPLAY is set. Xvfb picks a free display number itself and prints it on
// the pipe once it accepts connections (-displayfd), so tests starting in parallel never share
// or race for a number.
class Xvfb {
 public:
  Xvfb() {
    if (std::getenv("DISPLAY") != nullptr) return;
    const char* exe = "/usr/bin/Xvfb";
    if (!std::filesystem::exists(exe)) return;
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 3);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    char* argv[] = {const_cast<char*>(exe), const_cast<char*>("-displayfd"), const_cast<char*>("3"),
                    const_cast<char*>("-screen"), const_cast<char*>("0"), const_cast<char*>("640x480x24"),
                    const_cast<char*>("-nolisten"), const_cast<char*>("tcp"), nullptr};
    const int rc = posix_spawn(&pid_, exe, &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    std::string number;
    char ch = 0;
    while (rc == 0 && ::read(fds[0], &ch, 1) == 1 && ch != '\n') number += ch;
    ::close(fds[0]);
    if (rc != 0 || number.empty()) return;
    ::setenv("DISPLAY", (":" + number).c_str(), 1);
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
