// vl::tutor::ImGuiShell, PictureTexture, beside, palatogram (imgui_shell.hpp).
#include "visemelab/tutor/imgui_shell.hpp"

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>

#include "visemelab/runner/window.hpp"

namespace vl::tutor {

namespace {

std::vector<KeyPress> g_pressed;  ///< GLFW's callback has no user pointer of ours: one shell at a time

void on_key(GLFWwindow*, int key, int, int action, int mods) {
  if (action == GLFW_PRESS || (action == GLFW_REPEAT && (key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT))) {
    g_pressed.push_back({key, mods});
  }
}

}  // namespace

ImGuiShell::ImGuiShell(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.Fonts->AddFontFromFileTTF(runner::ui_font_path().c_str(), 17.0f);
  ImGui::StyleColorsDark();
  g_pressed.clear();
  // Ours first: ImGui's backend chains to the callbacks installed before it.
  glfwSetKeyCallback(window, &on_key);
  ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

ImGuiShell::~ImGuiShell() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

std::vector<KeyPress> ImGuiShell::take_keys() {
  std::vector<KeyPress> out;
  out.swap(g_pressed);
  // Typing in a text field is not a shortcut.
  if (ImGui::GetIO().WantTextInput) out.clear();
  return out;
}

void ImGuiShell::new_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiShell::render(int fb_w, int fb_h) {
  ImGui::Render();
  glViewport(0, 0, fb_w, fb_h);
  glClearColor(0.16f, 0.16f, 0.17f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

PictureTexture::PictureTexture() {
  GLuint t = 0;
  glGenTextures(1, &t);
  texture_ = t;
  glBindTexture(GL_TEXTURE_2D, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

PictureTexture::~PictureTexture() {
  const GLuint t = texture_;
  glDeleteTextures(1, &t);
}

void PictureTexture::upload(const render::Image& image) {
  width_px_ = image.width_px;
  height_px_ = image.height_px;
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width_px, image.height_px, 0, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
}

void PictureTexture::show() const {
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_)),
               {static_cast<float>(width_px_), static_cast<float>(height_px_)});
}

render::Image beside(const std::vector<render::Image>& images) {
  int w = -8;
  for (const render::Image& i : images) w += i.width_px + 8;
  render::Image out(std::max(w, 1), images.empty() ? 1 : images.front().height_px);
  std::fill(out.rgb.begin(), out.rgb.end(), std::uint8_t{40});
  int x0 = 0;
  for (const render::Image& i : images) {
    for (int y = 0; y < i.height_px && y < out.height_px; ++y) std::copy_n(i.pixel(0, y), 3 * i.width_px, out.pixel(x0, y));
    x0 += i.width_px + 8;
  }
  return out;
}

void palatogram(const std::vector<std::pair<int, int>>& grid, const std::vector<bool>& contacts, const std::vector<bool>* natural) {
  int rows = 1, cols = 1;
  for (const auto& [r, c] : grid) rows = std::max(rows, r), cols = std::max(cols, c);
  const float cell = 22.0f;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const ImVec2 centre{o.x + (static_cast<float>(grid[i].second) - 0.5f) * cell, o.y + (static_cast<float>(grid[i].first) - 0.5f) * cell};
    if (i < contacts.size() && contacts[i]) draw->AddCircleFilled(centre, 0.36f * cell, IM_COL32(250, 210, 0, 255));
    else draw->AddCircle(centre, 0.36f * cell, IM_COL32(200, 200, 200, 255), 0, 1.5f);
    if (natural && i < natural->size() && (*natural)[i]) draw->AddCircle(centre, 0.48f * cell, IM_COL32(60, 220, 255, 255), 0, 2.5f);
  }
  ImGui::Dummy({cell * static_cast<float>(cols), cell * static_cast<float>(rows)});
}

}  // namespace vl::tutor
