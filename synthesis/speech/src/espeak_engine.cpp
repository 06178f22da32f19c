// espeak-ng is a process-global engine: one mutex guards every call, and the synthesis
// callback writes into the Utterance of the call in progress.
//
// Every utterance is synthesised in a fresh copy of an engine that was initialised but has
// never spoken. espeak-ng 1.51 keeps timing state from one utterance to the next that no API
// call resets (not espeak_SetVoiceByName, not espeak_Terminate + espeak_Initialize): after
// "script" or "strict", a later "splash" has a final /sh/ 50 ms longer for the rest of the
// process, and most words' last events shift by a millisecond or more. In a forked copy that
// state dies with the copy, so a word's timing never depends on what was said before it
// (docs/architecture.md, "Pitfalls").
//
// The copies are not forked from the calling process itself: a fork costs time in proportion
// to the caller's memory (its page tables are copied), and a caller holding a whole lexicon's
// audio made every later fork several times slower. Instead, right after initialisation, a few
// small "spawner" processes are forked (one per core, at most four). Each reads requests on a
// socket, forks a short-lived speaker per request from its own small, never-spoken engine,
// and returns the speaker's answer. synthesize_all() keeps every spawner busy at once.
//
//   caller --request--> spawner --fork--> speaker (espeak_Synth, answer on a pipe, _exit)
//   caller <--answer--- spawner <--------
//
// A spawner ignores SIGINT (a Ctrl-C is the caller's to handle) and exits when the caller's end
// of its socket closes, that is when the caller exits or resets the spawners after an error.
#include "visemelab/speech/espeak_engine.hpp"

#include <espeak-ng/speak_lib.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "utterance_wire.hpp"

namespace vl::espeak {
namespace {

std::mutex g_engine_mutex;
bool g_initialised = false;
int g_sample_rate_hz = 0;
Utterance* g_current = nullptr;  // the utterance being synthesised (in a speaker process)

struct Spawner {
  pid_t pid = -1;
  int fd = -1;  ///< the caller's end of the socket
};
std::vector<Spawner> g_spawners;  // guarded by g_engine_mutex

// An answer's length field when the speaker failed.
constexpr std::uint64_t kFailed = std::numeric_limits<std::uint64_t>::max();

int on_synth(short* wav, int sample_count, espeak_EVENT* events) {
  if (g_current == nullptr) return 0;
  if (wav != nullptr && sample_count > 0) g_current->samples.insert(g_current->samples.end(), wav, wav + sample_count);
  for (espeak_EVENT* ev = events; ev != nullptr && ev->type != espeakEVENT_LIST_TERMINATED; ++ev) {
    if (ev->type != espeakEVENT_PHONEME) continue;
    // id.string holds up to 8 bytes, zero-terminated only when shorter.
    char name[9] = {};
    std::memcpy(name, ev->id.string, 8);
    g_current->events.push_back(PhonemeEvent{name, ev->audio_position / 1000.0});
  }
  return 0;  // 0: continue synthesis
}

// In a speaker: synthesise, send the answer, and leave without running atexit handlers or
// destructors (_exit).
[[noreturn]] void speak_and_exit(int fd, const std::string& text) {
  Utterance out;
  g_current = &out;
  const espeak_ERROR rc =
      espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr);
  g_current = nullptr;
  if (rc != EE_OK) _exit(1);
  const std::string bytes = wire::encode(out);
  _exit(wire::write_all(fd, bytes.data(), bytes.size()) ? 0 : 2);
}

// One request in a spawner: fork a speaker, collect its answer; nullopt if it failed.
std::optional<std::string> speak_in_speaker(int socket_fd, const std::string& text) {
  int fds[2];
  if (pipe(fds) != 0) return std::nullopt;
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    close(fds[0]);
    close(socket_fd);
    speak_and_exit(fds[1], text);
  }
  close(fds[1]);
  std::string bytes;
  const bool read_ok = wire::read_to_end(fds[0], bytes);
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!read_ok || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return bytes;
}

// A spawner's life: requests (length, text) in, answers (length or kFailed, bytes) out.
[[noreturn]] void spawner_main(int fd) {
  signal(SIGINT, SIG_IGN);
  // Nothing of the caller's stays open here (its files, its other spawners' sockets).
  if (fd > 3) close_range(3, static_cast<unsigned>(fd) - 1, 0);
  close_range(static_cast<unsigned>(fd) + 1, ~0u, 0);
  for (;;) {
    std::uint64_t length = 0;
    if (!wire::read_all(fd, &length, sizeof length)) _exit(0);
    std::string text(length, '\0');
    if (!wire::read_all(fd, text.data(), text.size())) _exit(0);
    const std::optional<std::string> answer = speak_in_speaker(fd, text);
    const std::uint64_t n = answer ? answer->size() : kFailed;
    if (!wire::write_all(fd, &n, sizeof n)) _exit(0);
    if (answer && !wire::write_all(fd, answer->data(), answer->size())) _exit(0);
  }
}

// Caller holds g_engine_mutex. Closing a spawner's socket ends it; it is then reaped.
void stop_spawners() {
  for (Spawner& s : g_spawners) {
    close(s.fd);
    while (waitpid(s.pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  g_spawners.clear();
}

// Caller holds g_engine_mutex; the engine is initialised and has never spoken here.
void start_spawners() {
  const std::size_t count = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 4);
  for (std::size_t i = 0; i < count; ++i) {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      throw std::runtime_error(std::string("espeak-ng: socketpair: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) {
      close(sv[0]);
      close(sv[1]);
      stop_spawners();
      throw std::runtime_error(std::string("espeak-ng: fork: ") + std::strerror(errno));
    }
    if (pid == 0) {
      close(sv[0]);
      spawner_main(sv[1]);
    }
    close(sv[1]);
    g_spawners.push_back(Spawner{pid, sv[0]});
  }
}

// Caller holds g_engine_mutex.
void ensure_initialised() {
  if (g_initialised) {
    if (g_spawners.empty()) start_spawners();  // after an error reset them
    return;
  }
  // espeakINITIALIZE_DONT_EXIT: report a missing data directory instead of exit()ing.
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                     espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
  if (rate <= 0) throw std::runtime_error("espeak-ng: initialisation failed (is espeak-ng-data installed?)");
  if (espeak_SetVoiceByName(kVoice) != EE_OK)
    throw std::runtime_error(std::string("espeak-ng: cannot select voice ") + kVoice);
  espeak_SetSynthCallback(on_synth);
  g_sample_rate_hz = rate;
  g_initialised = true;
  start_spawners();
}

void send_request(const Spawner& s, const std::string& text) {
  const std::uint64_t n = text.size();
  if (!wire::write_all(s.fd, &n, sizeof n) || !wire::write_all(s.fd, text.data(), text.size()))
    throw std::runtime_error(std::string("espeak-ng: the synthesis process is gone: ") + std::strerror(errno));
}

Utterance receive_answer(const Spawner& s, const std::string& text) {
  std::uint64_t n = 0;
  if (!wire::read_all(s.fd, &n, sizeof n)) throw std::runtime_error("espeak-ng: the synthesis process ended unexpectedly");
  if (n == kFailed) throw std::runtime_error("espeak-ng: synthesis failed for \"" + text + "\"");
  std::string bytes(n, '\0');
  if (!wire::read_all(s.fd, bytes.data(), bytes.size()))
    throw std::runtime_error("espeak-ng: the synthesis process ended unexpectedly");
  return wire::decode(bytes, g_sample_rate_hz);
}

// Caller holds g_engine_mutex. Every spawner gets a request while requests remain; answers are
// taken in whatever order the spawners finish.
std::vector<Utterance> speak_all(const std::vector<std::string>& texts) {
  std::vector<Utterance> out(texts.size());
  std::vector<std::optional<std::size_t>> working_on(g_spawners.size());
  std::size_t next = 0, done = 0;
  try {
    while (done < texts.size()) {
      for (std::size_t s = 0; s < g_spawners.size() && next < texts.size(); ++s)
        if (!working_on[s]) {
          send_request(g_spawners[s], texts[next]);
          working_on[s] = next++;
        }
      std::vector<pollfd> fds;
      std::vector<std::size_t> which;
      for (std::size_t s = 0; s < g_spawners.size(); ++s)
        if (working_on[s]) {
          fds.push_back(pollfd{g_spawners[s].fd, POLLIN, 0});
          which.push_back(s);
        }
      if (poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("espeak-ng: poll: ") + std::strerror(errno));
      }
      for (std::size_t k = 0; k < fds.size(); ++k) {
        if (fds[k].revents == 0) continue;
        const std::size_t s = which[k], index = *working_on[s];
        out[index] = receive_answer(g_spawners[s], texts[index]);  // the spawner sends it whole
        working_on[s].reset();
        ++done;
      }
    }
  } catch (...) {
    // Answers may still be on their way: start over with fresh spawners on the next call.
    stop_spawners();
    throw;
  }
  return out;
}

}  // namespace

std::vector<Utterance> synthesize_all(const std::vector<std::string>& texts) {
  std::lock_guard lock(g_engine_mutex);
  ensure_initialised();
  return speak_all(texts);
}

Utterance synthesize(std::string_view text) {
  std::lock_guard lock(g_engine_mutex);
  ensure_initialised();
  return std::move(speak_all({std::string(text)}).front());
}

std::string version() {
  std::lock_guard lock(g_engine_mutex);
  ensure_initialised();
  const char* data_path = nullptr;
  return espeak_Info(&data_path);
}

}  // namespace vl::espeak
