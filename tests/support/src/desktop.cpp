#include "visemelab/test/desktop.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace vl::test {
namespace {

std::vector<std::string> merged_environment(const Env& extra) {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    const auto eq = kv.find('=');
    if (eq != std::string::npos) env[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const auto& [k, v] : extra) env[k] = v;
  std::vector<std::string> out;
  for (const auto& [k, v] : env) out.push_back(k + "=" + v);
  return out;
}

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace

Process::Process(const std::vector<std::string>& argv, const Env& extra_env, bool capture_stdout,
                 const std::filesystem::path& stderr_file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  int pipe_fd[2] = {-1, -1};
  if (capture_stdout) {
    if (pipe(pipe_fd) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
    posix_spawn_file_actions_addclose(&actions, pipe_fd[1]);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  }
  const std::string err = stderr_file.empty() ? "/dev/null" : stderr_file.string();
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::vector<std::string> env = merged_environment(extra_env);
  std::vector<char*> envp;
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (capture_stdout) {
    close(pipe_fd[1]);
    out_fd_ = pipe_fd[0];
  }
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
}

Process::~Process() {
  if (running()) {
    ::kill(pid_, SIGKILL);
    wait(10);
  }
  if (out_fd_ >= 0) close(out_fd_);
}

std::optional<std::string> Process::read_line(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    const auto nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return line;
    }
    if (out_fd_ < 0) return std::nullopt;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd p{out_fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buf[4096];
    const ssize_t n = read(out_fd_, buf, sizeof buf);
    if (n <= 0) {
      close(out_fd_);
      out_fd_ = -1;
      if (buffer_.empty()) return std::nullopt;
      std::string rest;
      rest.swap(buffer_);
      return rest;
    }
    buffer_.append(buf, static_cast<std::size_t>(n));
  }
}

void Process::kill_now(int signal) {
  if (!exited_) ::kill(pid_, signal);
}

bool Process::running() {
  if (exited_ || pid_ <= 0) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) exited_ = true;
  return !exited_;
}

std::optional<int> Process::wait(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
    sleep_s(0.01);
  }
  if (WIFEXITED(status_)) return WEXITSTATUS(status_);
  if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
  return -1;
}

RunResult run_program(const std::vector<std::string>& argv, const Env& extra_env, double timeout_s) {
  const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                    ("vl-runner-test-" + std::to_string(getpid()) + ".stderr");
  std::filesystem::remove(log);
  RunResult r;
  {
    Process p(argv, extra_env, /*capture_stdout=*/true, log);
    while (auto line = p.read_line(timeout_s)) r.output += *line + "\n";
    auto code = p.wait(timeout_s);
    r.exit_code = code ? *code : -1;
  }
  std::ifstream err(log);
  r.output += std::string(std::istreambuf_iterator<char>(err), {});
  std::filesystem::remove(log);
  return r;
}

VirtualDisplay::VirtualDisplay() {
  // Xvfb picks a free display number itself and prints it once it accepts connections
  // (-displayfd). Choosing a number here by looking for lock files raced with window tests
  // starting in parallel (ctest -j2): two tests ended up on one server.
  server_ = std::make_unique<Process>(
      std::vector<std::string>{"Xvfb", "-displayfd", "1", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"},
      Env{}, /*capture_stdout=*/true);
  std::optional<std::string> number = server_->read_line(30);
  while (number && !number->empty() && (number->back() == '\n' || number->back() == '\r')) number->pop_back();
  if (!number || number->empty() || number->find_first_not_of("0123456789") != std::string::npos) {
    server_.reset();
    throw std::runtime_error("Xvfb did not report its display number");
  }
  name_ = ":" + *number;
}

VirtualDisplay::~VirtualDisplay() {
  if (server_) {
    server_->kill_now(SIGTERM);
    server_->wait(5);
  }
}

JackDummy::JackDummy(const std::filesystem::path& work_dir, int rate_hz, int period) {
  server_name_ = "visemelab-test-" + std::to_string(getpid());
  asoundrc_ = work_dir / "asoundrc";
  std::ofstream(asoundrc_) << "# The `jack` PCM: ALSA's jack plugin on the private dummy server.\n"
                              "pcm.jack {\n  type jack\n  playback_ports {\n"
                              "    0 system:playback_1\n    1 system:playback_2\n  }\n}\n";
  server_ = std::make_unique<Process>(std::vector<std::string>{"jackd", "-n", server_name_, "--no-realtime", "-d",
                                                               "dummy", "-r", std::to_string(rate_hz), "-p",
                                                               std::to_string(period)},
                                      Env{}, false, work_dir / "jackd.log");
  for (int i = 0; i < 100; ++i) {
    RunResult r = run_program({"jack_lsp"}, {{"JACK_DEFAULT_SERVER", server_name_}}, 10);
    if (r.exit_code == 0 && r.output.find("system:playback_1") != std::string::npos) return;
    sleep_s(0.1);
  }
  throw std::runtime_error("jackd dummy server did not come up (see " + (work_dir / "jackd.log").string() + ")");
}

JackDummy::~JackDummy() {
  server_->kill_now(SIGTERM);
  if (!server_->wait(5)) server_->kill_now(SIGKILL);
}

Env JackDummy::env() const {
  return {{"JACK_DEFAULT_SERVER", server_name_},
          {"JACK_NO_START_SERVER", "1"},
          {"ALSA_CONFIG_PATH", "/usr/share/alsa/alsa.conf:" + asoundrc_.string()}};
}

nlohmann::json EventFollower::wait_for(const std::string& type, double timeout_s,
                                       const std::function<bool(const nlohmann::json&)>& match) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) throw std::runtime_error("timed out waiting for event " + type);
    auto line = process_.read_line(left);
    if (!line) throw std::runtime_error("runner output ended before event " + type);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(*line);
    } catch (const std::exception&) {
      throw std::runtime_error("runner printed a line that is not JSON: " + *line);
    }
    seen_.push_back(j);
    if (j.value("type", "") == type && (!match || match(j))) return j;
  }
}

std::vector<nlohmann::json> EventFollower::of_type(const std::string& type) const {
  std::vector<nlohmann::json> out;
  for (const auto& j : seen_) if (j.value("type", "") == type) out.push_back(j);
  return out;
}

Typist::Typist(std::string display, const std::string& window_name, std::function<std::string()> explain)
    : display_(std::move(display)), name_(window_name), explain_(std::move(explain)) {
  if (!find_window(30.0)) {
    const RunResult tree = run_program({"xwininfo", "-root", "-tree"}, {{"DISPLAY", display_}}, 10);
    fail("xdotool found no window named '" + name_ + "' on " + display_ + " within 30 s; the display holds:\n" +
         tree.output);
  }
}

void Typist::fail(const std::string& what) const {
  throw std::runtime_error(what + (explain_ ? "\n" + explain_() : std::string()));
}

bool Typist::find_window(double timeout_s) {
  // Polled here rather than with `xdotool search --sync`, which has no timeout of its own: a
  // window that never appears must fail the test in seconds and say what the display holds.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  RunResult r;
  while (true) {
    r = run_program({"xdotool", "search", "--name", name_}, {{"DISPLAY", display_}}, 10);
    if (r.exit_code == 0 && !r.output.empty()) break;
    if (std::chrono::steady_clock::now() > deadline) return false;
    sleep_s(0.2);
  }
  // Newest window last: a killed runner's window may linger briefly.
  std::string out = r.output;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  wid_ = out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1);
  run_program({"xdotool", "windowfocus", "--sync", wid_}, {{"DISPLAY", display_}}, 30);
  return true;
}

void Typist::send(const std::vector<std::string>& before, const std::vector<std::string>& after, const char* what) {
  for (int attempt = 0;; ++attempt) {
    std::vector<std::string> cmd = before;
    cmd.push_back(wid_);
    cmd.insert(cmd.end(), after.begin(), after.end());
    RunResult r = run_program(cmd, {{"DISPLAY", display_}}, 30);
    if (r.exit_code == 0) return;
    if (attempt >= 5 || r.output.find("BadWindow") == std::string::npos)
      fail(std::string("xdotool ") + what + " failed: " + r.output);
    // BadWindow: the window went away while xdotool was using it. Either the key ended the
    // program (the runner closes its window on the press of the closing screen's key, before
    // xdotool sends the release) and there is no window to retry on, or the id was a killed
    // runner's lingering window and the live one is found again. Whether a final key did its
    // work is for the test to check (the runner's events and exit status), not for a retry,
    // which could type twice.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (!find_window(2.0)) return;
  }
}

void Typist::type(const std::string& text) { send({"xdotool", "type", "--window"}, {"--delay", "20", text}, "type"); }

void Typist::key(const std::string& keysym) { send({"xdotool", "key", "--window"}, {keysym}, "key"); }

void Typist::press(const std::string& keysym, int hold_ms) {
  send({"xdotool", "keydown", "--window"}, {keysym}, "keydown");
  std::this_thread::sleep_for(std::chrono::milliseconds(hold_ms));
  send({"xdotool", "keyup", "--window"}, {keysym}, "keyup");
}

void Typist::click(int x_px, int y_px) {
  send({"xdotool", "mousemove", "--window"}, {std::to_string(x_px), std::to_string(y_px), "click", "1"}, "click");
}

void screenshot(const std::string& display, const std::string& window, const std::filesystem::path& png) {
  RunResult r = run_program({"import", "-display", display, "-window", window, png.string()}, {{"DISPLAY", display}}, 60);
  if (r.exit_code != 0) throw std::runtime_error("import failed: " + r.output);
}

}  // namespace vl::test
