// GLFW + OpenGL 3.3 core + Dear ImGui implementation of the runner's Window.
//
// ImGui is used only as a text and image painter (its background draw list): input goes
// straight from GLFW's callbacks into our own queue with timestamps, so that the session, not
// a widget library, decides what a key means and when it happened.
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "visemelab/common/error.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/runner/window.hpp"

namespace vl::runner {
namespace {

// The installed copy carries its font (data_root()/fonts, README "Installing"); a build folder
// uses Debian's fonts-dejavu-core, the same file.
constexpr const char* kSystemFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}  // namespace

std::string ui_font_path() {
  const std::filesystem::path bundled = data_path("fonts/DejaVuSans.ttf");
  const std::string font = std::filesystem::exists(bundled) ? bundled.string() : std::string(kSystemFontPath);
  if (!std::filesystem::exists(font)) throw std::runtime_error("font missing: " + font + " (Debian package fonts-dejavu-core)");
  return font;
}

namespace {
// Pixel heights in a 1280x720 window; scaled with the window (see the constructor).
constexpr float kFontPx720[] = {26.0f, 38.0f, 54.0f, 104.0f};
// Neutral mid-grey background, near-white text (a common psychophysics screen).
constexpr float kBackground[3] = {0.42f, 0.42f, 0.42f};

std::string g_last_glfw_error;
void on_glfw_error(int code, const char* text) {
  g_last_glfw_error = "GLFW error " + std::to_string(code) + ": " + (text ? text : "");
}

ImU32 tone_colour(TextTone tone) {
  switch (tone) {
    case TextTone::dim: return IM_COL32(215, 215, 215, 255);
    case TextTone::warning: return IM_COL32(255, 226, 120, 255);
    case TextTone::normal: break;
  }
  return IM_COL32(250, 250, 250, 255);
}

class GlfwWindow final : public Window {
 public:
  explicit GlfwWindow(const WindowOptions& opt) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
      throw std::runtime_error("cannot open a window (is DISPLAY set?): " + g_last_glfw_error);
    }
    int monitor_count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&monitor_count);
    if (opt.monitor < 0 || opt.monitor >= std::max(monitor_count, 1)) {
      glfwTerminate();
      throw OptionError("monitor", "monitor " + std::to_string(opt.monitor) + " does not exist (" +
                                       std::to_string(monitor_count) + " connected, numbered from 0)");
    }
    GLFWmonitor* monitor = monitor_count > 0 ? monitors[opt.monitor] : nullptr;
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    refresh_hz_ = mode ? mode->refreshRate : 0.0;

    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    int w = opt.width_px, h = opt.height_px;
    if (opt.fullscreen && mode) {
      glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
      w = mode->width;
      h = mode->height;
    }
    window_ = glfwCreateWindow(w, h, opt.title.c_str(), opt.fullscreen ? monitor : nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw std::runtime_error("cannot create an OpenGL 3.3 core window: " + g_last_glfw_error);
    }
    if (!opt.fullscreen && monitor) {
      int mx = 0, my = 0;
      glfwGetMonitorPos(monitor, &mx, &my);
      glfwSetWindowPos(window_, mx, my);
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window_, this);
    glfwSetCharCallback(window_, [](GLFWwindow* wnd, unsigned int cp) {
      static_cast<GlfwWindow*>(glfwGetWindowUserPointer(wnd))->push({KeyInput::Kind::character, cp, monotonic_now()});
    });
    glfwSetKeyCallback(window_, [](GLFWwindow* wnd, int key, int, int action, int) {
      if (action == GLFW_RELEASE) return;
      KeyInput in{KeyInput::Kind::character, 0, monotonic_now()};
      if (key == GLFW_KEY_BACKSPACE) in.kind = KeyInput::Kind::backspace;
      else if (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER) in.kind = KeyInput::Kind::enter;
      else if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) in.kind = KeyInput::Kind::escape;
      else return;
      static_cast<GlfwWindow*>(glfwGetWindowUserPointer(wnd))->push(in);
    });
    glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    const std::string font = ui_font_path();
    // Designed for 1280x720: scale by the tighter dimension so 4:3 and 5:4 screens fit too.
    const float scale = std::min(static_cast<float>(fb_h_) / 720.0f, static_cast<float>(fb_w_) / 1280.0f);
    for (int i = 0; i < 4; ++i) {
      font_px_[i] = kFontPx720[i] * scale;
      fonts_[i] = io.Fonts->AddFontFromFileTTF(font.c_str(), font_px_[i]);
      if (!fonts_[i]) throw std::runtime_error("cannot load font " + font);
    }
    ImGui_ImplGlfw_InitForOpenGL(window_, /*install_callbacks=*/false);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    std::ostringstream d;
    d << "GLFW " << glfwGetVersionString() << "; OpenGL " << glGetString(GL_VERSION) << "; "
      << glGetString(GL_RENDERER) << "; " << fb_w_ << "x" << fb_h_
      << (opt.fullscreen ? " fullscreen" : " windowed");
    description_ = d.str();
  }

  ~GlfwWindow() override {
    if (texture_) glDeleteTextures(1, &texture_);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  int width_px() const override { return fb_w_; }
  int height_px() const override { return fb_h_; }
  double nominal_refresh_hz() const override { return refresh_hz_; }
  std::string description() const override { return description_; }

  void poll() override { glfwPollEvents(); }
  void wait_for_input(double timeout_s) override {
    if (timeout_s > 0) glfwWaitEventsTimeout(timeout_s);
    else glfwPollEvents();
  }
  std::vector<KeyInput> take_input() override {
    std::vector<KeyInput> out;
    out.swap(queue_);
    return out;
  }
  bool close_requested() const override { return glfwWindowShouldClose(window_); }

  void begin_frame() override {
    glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    draw_ = ImGui::GetBackgroundDrawList();
  }

  void draw_text(std::string_view utf8, TextSize size, ScreenPoint at, Align align,
                 TextTone tone) override {
    const int i = static_cast<int>(size);
    const char* b = utf8.data();
    const char* e = b + utf8.size();
    const ImVec2 extent = fonts_[i]->CalcTextSizeA(font_px_[i], FLT_MAX, 0.0f, b, e);
    float x = at.x * fb_w_;
    if (align == Align::centre) x -= extent.x * 0.5f;
    const float y = at.y * fb_h_ - extent.y * 0.5f;
    draw_->AddText(fonts_[i], font_px_[i], ImVec2(std::round(x), std::round(y)), tone_colour(tone), b, e);
  }

  float text_width(std::string_view utf8, TextSize size) const override {
    const int i = static_cast<int>(size);
    return fonts_[i]->CalcTextSizeA(font_px_[i], FLT_MAX, 0.0f, utf8.data(), utf8.data() + utf8.size()).x /
           static_cast<float>(fb_w_);
  }

  void draw_video_frame(const media::RgbFrameView& f, ScreenPoint centre, float max_w, float max_h) override {
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (f.width != tex_w_ || f.height != tex_h_) {
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, f.width, f.height, 0, GL_RGB, GL_UNSIGNED_BYTE, f.pixels);
      tex_w_ = f.width;
      tex_h_ = f.height;
    } else {
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, f.width, f.height, GL_RGB, GL_UNSIGNED_BYTE, f.pixels);
    }
    const float scale = std::min(max_w * fb_w_ / f.width, max_h * fb_h_ / f.height);
    const float w = std::round(f.width * scale), h = std::round(f.height * scale);
    const float x0 = std::round(centre.x * fb_w_ - w * 0.5f), y0 = std::round(centre.y * fb_h_ - h * 0.5f);
    draw_->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_)), ImVec2(x0, y0),
                    ImVec2(x0 + w, y0 + h));
  }

  void finish_drawing() override {
    if (drawn_) return;
    ImGui::Render();
    glViewport(0, 0, fb_w_, fb_h_);
    glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();
    drawn_ = true;
  }

  TimePoint present() override {
    finish_drawing();
    glfwSwapBuffers(window_);
    glFinish();
    drawn_ = false;
    return monotonic_now();
  }

 private:
  void push(const KeyInput& in) { queue_.push_back(in); }

  GLFWwindow* window_ = nullptr;
  int fb_w_ = 0, fb_h_ = 0;
  double refresh_hz_ = 0;
  std::string description_;
  ImFont* fonts_[4] = {};
  float font_px_[4] = {};
  ImDrawList* draw_ = nullptr;
  bool drawn_ = false;
  GLuint texture_ = 0;
  int tex_w_ = 0, tex_h_ = 0;
  std::vector<KeyInput> queue_;
};

}  // namespace

std::unique_ptr<Window> open_window(const WindowOptions& options) {
  return std::make_unique<GlfwWindow>(options);
}

}  // namespace vl::runner
