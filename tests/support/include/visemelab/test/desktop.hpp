// The desktop a participant sits at, for tests that need a real display or audio device: child
// processes (the real `visemelab` binary, Xvfb, jackd, xdotool, ImageMagick's import), a
// private X server and JACK dummy server, typing as a participant would, and a follower for
// the runner's JSON event lines. Each fixture owns what it starts and stops it in its
// destructor. (Test clips: clip_maker.hpp; temporary folders: temp_dir.hpp, process.hpp.)
//   vl::test::VirtualDisplay x;   vl::test::JackDummy jack(dir);
//   vl::test::Process runner({VISEMELAB_CLI, "run", ...}, jack.env(), /*capture_stdout=*/true);
//   vl::test::EventFollower events(runner);   events.wait_for("instructions_shown");
#pragma once
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vl::test {

using Env = std::map<std::string, std::string>;

/// A child process; stdout optionally captured through a pipe (line by line).
class Process {
 public:
  Process(const std::vector<std::string>& argv, const Env& extra_env = {}, bool capture_stdout = false,
          const std::filesystem::path& stderr_file = {});
  ~Process();  ///< SIGKILLs the child if still running
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  /// Next stdout line, or nullopt at EOF or when `timeout_s` passed.
  std::optional<std::string> read_line(double timeout_s);
  void kill_now(int signal);
  /// Waits for exit; returns the exit code, 128+signal if killed, or nullopt on timeout.
  std::optional<int> wait(double timeout_s);
  bool running();

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string buffer_;
  bool exited_ = false;
  int status_ = 0;
};

/// Runs to completion; returns exit code and stdout+stderr.
struct RunResult {
  int exit_code = -1;
  std::string output;
};
RunResult run_program(const std::vector<std::string>& argv, const Env& extra_env = {}, double timeout_s = 120);

/// An Xvfb server on a display number it picks itself (-displayfd), 1280x1024x24.
class VirtualDisplay {
 public:
  VirtualDisplay();
  ~VirtualDisplay();
  const std::string& name() const { return name_; }   ///< ":93"
 private:
  std::string name_;
  std::unique_ptr<Process> server_;
};

/// A JACK dummy server (real-time paced, no sound card) with a private name, and an ALSA
/// configuration that defines the `jack` PCM on it; env() gives the variables a client needs.
class JackDummy {
 public:
  explicit JackDummy(const std::filesystem::path& work_dir, int rate_hz = 22050, int period = 1024);
  ~JackDummy();
  Env env() const;
 private:
  std::string server_name_;
  std::filesystem::path asoundrc_;
  std::unique_ptr<Process> server_;
};

/// Follows the runner's --events - stdout.
class EventFollower {
 public:
  explicit EventFollower(Process& p) : process_(p) {}
  /// Reads lines until one with "type" == type (and `match` true); throws on timeout / EOF.
  nlohmann::json wait_for(const std::string& type, double timeout_s = 30,
                          const std::function<bool(const nlohmann::json&)>& match = {});
  const std::vector<nlohmann::json>& seen() const { return seen_; }
  std::vector<nlohmann::json> of_type(const std::string& type) const;
 private:
  Process& process_;
  std::vector<nlohmann::json> seen_;
};

/// xdotool typing into the window named like `name` on `display`, as a participant would.
// After a runner is killed, the X server may list its dead window for a moment, so a search
// can return a stale id: Typist takes the newest match (highest id) and, if the server answers
// BadWindow, searches again and resends.
class Typist {
 public:
  /// `explain`, if given, is called when typing fails and its text is added to the error
  /// (the test passes the program's exit status, events and stderr).
  Typist(std::string display, const std::string& window_name, std::function<std::string()> explain = {});
  void type(const std::string& text);
  void key(const std::string& keysym);   ///< "Return", "BackSpace", "Escape", "ctrl+s"
  /// Presses `keysym` (with its modifiers, "ctrl+a"), holds it `hold_ms` and releases it, as a
  /// hand does: a program that looks at which keys are down once a frame (Dear ImGui 1.86's text
  /// fields) misses a press and release that both fall between two frames.
  void press(const std::string& keysym, int hold_ms = 120);
  /// Moves the pointer to (x, y) in the window's pixels and clicks the left button.
  void click(int x_px, int y_px);
  const std::string& window_id() const { return wid_; }
 private:
  /// Finds the newest window named like `name_` within `timeout_s`; false if there is none.
  bool find_window(double timeout_s);
  void send(const std::vector<std::string>& command_before_window, const std::vector<std::string>& after,
            const char* what);
  [[noreturn]] void fail(const std::string& what) const;
  std::string display_, name_, wid_;
  std::function<std::string()> explain_;
};

/// Screenshot of one window (an xdotool id; "root" for the whole display) as PNG, with
/// ImageMagick's `import -window`.
void screenshot(const std::string& display, const std::string& window, const std::filesystem::path& png);

}  // namespace vl::test
