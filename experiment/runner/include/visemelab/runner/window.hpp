// The runner's platform layer: one window, keyboard input with monotonic timestamps, and a
// small drawing vocabulary (text in a real font, one video frame), behind one interface.
//
// The session logic (session.hpp) talks only to this interface, so the platform (GLFW +
// OpenGL 3.3 core + Dear ImGui with DejaVu Sans today) can change without touching the flow.
// A frame is drawn between begin_frame() and present(); present() swaps with swap interval 1
// and returns when the swap call returned (see frame_pacer.hpp for why that is not trusted
// blindly).
//
//   auto win = vl::runner::open_window({.title = "visemelab run", .width_px = 1280, .height_px = 720});
//   win->begin_frame();
//   win->draw_text("Press a key to start", vl::runner::TextSize::large, {0.5f, 0.5f});
//   vl::TimePoint shown = win->present();
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/media/rgb_frame.hpp"
#include "visemelab/common/clock.hpp"

namespace vl::runner {

/// The user-interface font (DejaVu Sans): the installed copy's (data_root()/fonts) or Debian's
/// fonts-dejavu-core file. Throws std::runtime_error naming the file and the package if missing.
std::string ui_font_path();

struct WindowOptions {
  std::string title = "visemelab run";
  bool fullscreen = false;
  int width_px = 1280;    ///< windowed size (ignored when fullscreen: the monitor's mode is used)
  int height_px = 720;
  int monitor = 0;        ///< 0-based index into the connected monitors
};

/// One keyboard event as the session sees it. Characters come from the text-input path (so
/// keyboard layouts are honoured); the editing keys from the key path.
struct KeyInput {
  enum class Kind { character, backspace, enter, escape };
  Kind kind = Kind::character;
  char32_t codepoint = 0;  ///< for Kind::character
  TimePoint time;          ///< monotonic time the platform delivered it
};

/// Text sizes scale with the window (designed for 1280x720; the tighter dimension decides).
enum class TextSize { small, medium, large, huge };
enum class TextTone { normal, dim, warning };
enum class Align { left, centre };

/// A position as fractions of the window (0,0 top left; 1,1 bottom right).
struct ScreenPoint {
  float x = 0.5f;
  float y = 0.5f;
};

class Window {
 public:
  virtual ~Window() = default;

  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
  /// The monitor's nominal refresh rate, or 0 if the platform does not report one.
  virtual double nominal_refresh_hz() const = 0;
  /// Platform description for the log ("GLFW 3.3.8 X11 GLX, OpenGL 4.5 (Core Profile) Mesa ...").
  virtual std::string description() const = 0;

  /// Collects pending input (never blocks).
  virtual void poll() = 0;
  /// Blocks until input arrives or the timeout passes, then collects it.
  virtual void wait_for_input(double timeout_s) = 0;
  /// Input collected since the last call, oldest first.
  virtual std::vector<KeyInput> take_input() = 0;
  /// True once the window system asked the window to close.
  virtual bool close_requested() const = 0;

  /// Starts a frame: clears to the neutral background.
  virtual void begin_frame() = 0;
  /// Draws UTF-8 text; `at` is the centre (Align::centre) or the left end (Align::left) of
  /// the text's baseline box, vertically centred.
  virtual void draw_text(std::string_view utf8, TextSize size, ScreenPoint at,
                         Align align = Align::centre, TextTone tone = TextTone::normal) = 0;
  /// Width of `utf8` at `size` as a fraction of the window width.
  virtual float text_width(std::string_view utf8, TextSize size) const = 0;
  /// Uploads a video frame (replacing the previous one) and draws it centred at `centre`,
  /// scaled uniformly so that it fits `max_width` x `max_height` (fractions of the window).
  virtual void draw_video_frame(const media::RgbFrameView& frame, ScreenPoint centre, float max_width,
                                float max_height) = 0;
  /// Renders the frame into the back buffer and waits until that is done, so that a later
  /// present() costs only the swap: draw early, flip at the deadline. Optional (present()
  /// calls it if needed).
  virtual void finish_drawing() = 0;
  /// Ends the frame and swaps buffers (swap interval 1); returns when the swap has been
  /// executed (glFinish after the swap), which is the best platform estimate of "shown".
  virtual TimePoint present() = 0;
};

/// Opens the GLFW + OpenGL 3.3 core window. Throws std::runtime_error (with GLFW's message)
/// if there is no display or no suitable context, OptionError("monitor", ...) if `monitor` does not exist.
std::unique_ptr<Window> open_window(const WindowOptions& options);

}  // namespace vl::runner
