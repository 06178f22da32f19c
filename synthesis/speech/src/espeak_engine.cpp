// espeak-ng is a process-global engine: one mutex guards every call, and the synthesis
// callback writes into the Utterance of the call in progress (reachable only under the lock).
#include "visemelab/speech/espeak_engine.hpp"

#include <espeak-ng/speak_lib.h>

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

}  // namespace

Utterance synthesize(std::string_view text) {
  std::lock_guard lock(g_engine_mutex);
  ensure_initialised();
  Utterance out;
  out.sample_rate_hz = g_sample_rate_hz;
  const std::string buffer(text);
  g_current = &out;
  const espeak_ERROR rc = espeak_Synth(buffer.c_str(), buffer.size() + 1, 0, POS_CHARACTER, 0,
                                       espeakCHARS_UTF8, nullptr, nullptr);
  g_current = nullptr;
  if (rc != EE_OK) throw std::runtime_error("espeak-ng: synthesis failed for \"" + buffer + "\"");
  return out;
}

std::string version() {
  std::lock_guard lock(g_engine_mutex);
  ensure_initialised();
  const char* data_path = nullptr;
  return espeak_Info(&data_path);
}

}  // namespace vl::espeak
