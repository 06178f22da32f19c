// espeak-ng is a process-global engine: one mutex guards every call, and the synthesis
// callback writes into the Utterance of the call in progress (reachable only under the lock).
//
// Every utterance is synthesised in a forked child of the process, whose engine was initialised
// but has never spoken. espeak-ng 1.51 keeps timing state from one utterance to the next that no
// API call resets (not espeak_SetVoiceByName, not espeak_Terminate + espeak_Initialize): after
// "script" or "strict", a later "splash" has a final /sh/ 50 ms longer for the rest of the
// process. In a child that state dies with the child, so a word's timing never depends on what
// was said before it (docs/architecture.md, "Pitfalls"). A fork costs about 2 ms.
#include "visemelab/speech/espeak_engine.hpp"

#include <espeak-ng/speak_lib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace vl::espeak {
namespace {

std::mutex g_engine_mutex;
bool g_initialised = false;
int g_sample_rate_hz = 0;
Utterance* g_current = nullptr;  // the utterance being synthesised; guarded by g_engine_mutex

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

// Caller holds g_engine_mutex.
void ensure_initialised() {
  if (g_initialised) return;
  // espeakINITIALIZE_DONT_EXIT: report a missing data directory instead of exit()ing.
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                     espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
  if (rate <= 0) throw std::runtime_error("espeak-ng: initialisation failed (is espeak-ng-data installed?)");
  if (espeak_SetVoiceByName(kVoice) != EE_OK)
    throw std::runtime_error(std::string("espeak-ng: cannot select voice ") + kVoice);
  espeak_SetSynthCallback(on_synth);
  g_sample_rate_hz = rate;
  g_initialised = true;
}

// The child's answer on the pipe: samples (count, then int16s), events (count, then per event
// the mnemonic's length and bytes and the start in seconds). The child exits 0 when synthesis
// succeeded, 1 when espeak_Synth failed.
void put(std::string& out, const void* data, std::size_t n) { out.append(static_cast<const char*>(data), n); }

std::string encode(const Utterance& u) {
  std::string out;
  const std::uint64_t n_samples = u.samples.size(), n_events = u.events.size();
  put(out, &n_samples, sizeof n_samples);
  put(out, u.samples.data(), u.samples.size() * sizeof(std::int16_t));
  put(out, &n_events, sizeof n_events);
  for (const PhonemeEvent& e : u.events) {
    const std::uint64_t len = e.mnemonic.size();
    put(out, &len, sizeof len);
    put(out, e.mnemonic.data(), e.mnemonic.size());
    put(out, &e.start_s, sizeof e.start_s);
  }
  return out;
}

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  void get(void* data, std::size_t n) {
    if (bytes_.size() - pos_ < n) throw std::runtime_error("espeak-ng: truncated answer from the synthesis process");
    std::memcpy(data, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::uint64_t count() {
    std::uint64_t n = 0;
    get(&n, sizeof n);
    if (n > bytes_.size()) throw std::runtime_error("espeak-ng: malformed answer from the synthesis process");
    return n;
  }

 private:
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

Utterance decode(const std::string& bytes, int sample_rate_hz) {
  Reader r(bytes);
  Utterance u;
  u.sample_rate_hz = sample_rate_hz;
  u.samples.resize(r.count());
  r.get(u.samples.data(), u.samples.size() * sizeof(std::int16_t));
  u.events.resize(r.count());
  for (PhonemeEvent& e : u.events) {
    e.mnemonic.resize(r.count());
    r.get(e.mnemonic.data(), e.mnemonic.size());
    r.get(&e.start_s, sizeof e.start_s);
  }
  return u;
}

// In the child: synthesise, send the answer, and leave without running the parent's atexit
// handlers or destructors (_exit).
[[noreturn]] void speak_in_child(int fd, const std::string& text) {
  Utterance out;
  g_current = &out;
  const espeak_ERROR rc =
      espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr);
  g_current = nullptr;
  if (rc != EE_OK) _exit(1);
  const std::string bytes = encode(out);
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(2);
    done += static_cast<std::size_t>(n);
  }
  _exit(0);
}

}  // namespace

Utterance synthesize(std::string_view text) {
  std::lock_guard lock(g_engine_mutex);
  ensure_initialised();
  const std::string buffer(text);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("espeak-ng: pipe: ") + std::strerror(errno));
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(std::string("espeak-ng: fork: ") + std::strerror(errno));
  }
  if (child == 0) {
    close(fds[0]);
    speak_in_child(fds[1], buffer);
  }
  close(fds[1]);
  std::string bytes;
  char chunk[65536];
  for (;;) {
    const ssize_t n = read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("espeak-ng: synthesis failed for \"" + buffer + "\"");
  return decode(bytes, g_sample_rate_hz);
}

std::string version() {
  std::lock_guard lock(g_engine_mutex);
  ensure_initialised();
  const char* data_path = nullptr;
  return espeak_Info(&data_path);
}

}  // namespace vl::espeak
