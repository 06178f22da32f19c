// WAV output through libsndfile: PCM 16-bit mono at the speech's sample rate, written to a
// temporary file beside the target and committed atomically (vl::commit_file).
#include <sndfile.h>
#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/speech/speech.hpp"

namespace vl {

void write_wav(const std::filesystem::path& path, const Speech& speech) {
  if (speech.sample_rate_hz <= 0) throw std::invalid_argument("write_wav: no sample rate");
  const std::filesystem::path temp = path.string() + ".partial-" + std::to_string(::getpid());
  SF_INFO info{};
  info.samplerate = speech.sample_rate_hz;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* f = sf_open(temp.c_str(), SFM_WRITE, &info);
  if (f == nullptr) throw std::runtime_error(path.string() + ": cannot write WAV: " + sf_strerror(nullptr));

  std::ostringstream comment;
  comment << "phonemes:";
  for (const auto& p : speech.phonemes) comment << ' ' << arpabet(p.phoneme);
  comment << "; source: " << (speech.from_lexicon ? "lexicon sha256 " + speech.lexicon_sha256 : std::string("espeak-ng letter-to-sound"))
          << "; espeak-ng en-us: " << speech.espeak_transcription;
  const std::string software = "visemelab " + software_version();
  sf_set_string(f, SF_STR_SOFTWARE, software.c_str());
  sf_set_string(f, SF_STR_TITLE, speech.text.c_str());
  sf_set_string(f, SF_STR_COMMENT, comment.str().c_str());

  const auto count = static_cast<sf_count_t>(speech.samples.size());
  const sf_count_t written = sf_write_short(f, speech.samples.data(), count);
  const int close_rc = sf_close(f);
  if (written != count || close_rc != 0) {
    std::remove(temp.c_str());
    throw std::runtime_error(path.string() + ": writing WAV failed");
  }
  try {
    commit_file(temp, path);
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
}

}  // namespace vl
