// What the tutor's and the workbench's windows share around Dear ImGui (1.86, with its GLFW and
// OpenGL 3 backends, as the session runner uses them): the UI font and style, the keys pressed
// between two frames, a picture shown as one texture, and the palatogram panel.
//
//   vl::render::WindowContext window(1440, 820, "visemelab tutor");
//   vl::tutor::ImGuiShell ui(window.window());
//   vl::tutor::PictureTexture picture;
//   while (!window.should_close()) {
//     glfwWaitEventsTimeout(0.01);
//     for (const vl::tutor::KeyPress& k : ui.take_keys()) { ... }  // GLFW_KEY_*, GLFW_MOD_*
//     picture.upload(scene.draw(values, view));  // when it changed
//     ui.new_frame();  ...ImGui::Begin / picture.show() / End...  ui.render(fb_w, fb_h);
//     window.swap_buffers();
//   }
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "visemelab/render/image.hpp"

struct GLFWwindow;

namespace vl::tutor {

/// A key pressed (or an arrow key repeating): GLFW's key and modifier bits.
struct KeyPress {
  int key = 0;
  int mods = 0;
};

class ImGuiShell {
 public:
  /// Creates the ImGui context (no .ini or log file) with the UI font at 17 px and the dark
  /// style, and installs the key callback before ImGui's backend (which chains to it). One shell
  /// per process at a time.
  explicit ImGuiShell(GLFWwindow* window);
  ~ImGuiShell();
  ImGuiShell(const ImGuiShell&) = delete;
  ImGuiShell& operator=(const ImGuiShell&) = delete;

  /// The shortcut keys pressed since the last call, from GLFW's key callback: ImGui 1.86 sees
  /// only whether a key is down at each frame, so a press and release between two frames (a
  /// quick typist, xdotool) would be lost. Empty while a text field has the keyboard.
  std::vector<KeyPress> take_keys();

  void new_frame();
  /// Renders ImGui's frame over a cleared framebuffer of the given size.
  void render(int framebuffer_width_px, int framebuffer_height_px);
};

/// A picture in one GL texture, shown at its size in the current ImGui window.
class PictureTexture {
 public:
  PictureTexture();
  ~PictureTexture();
  PictureTexture(const PictureTexture&) = delete;
  PictureTexture& operator=(const PictureTexture&) = delete;
  void upload(const render::Image& image);
  void show() const;
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  std::uint32_t texture_ = 0;
  int width_px_ = 1, height_px_ = 1;
};

/// Pictures next to each other, 8 px apart, on dark grey (all the same height).
render::Image beside(const std::vector<render::Image>& images);

/// The palatogram in the current ImGui window: the layout's grid (`grid`: (row, column) from 1,
/// front row at the top, the talker's left on the left), an electrode the tongue touches filled
/// yellow. With `natural` (a recording's pattern, same order), its touched electrodes are ringed
/// in cyan, so the synthetic and the natural pattern are seen at once.
void palatogram(const std::vector<std::pair<int, int>>& grid, const std::vector<bool>& contacts,
                const std::vector<bool>* natural = nullptr);

}  // namespace vl::tutor
