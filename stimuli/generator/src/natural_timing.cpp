#include "visemelab/stimuli/natural_timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "visemelab/alignment/aligner.hpp"
#include "visemelab/alignment/alignment_output.hpp"
#include "visemelab/alignment/natural_recordings.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/worker_pool.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

constexpr int kAudioRate_hz = 22050;  // speech.wav's rate (docs/formats.md §5)

// The one natural talker of the set: the talker whose rows have no parameter set.
std::string natural_talker(const StimulusManifest& m) {
  std::set<std::string> natural;
  for (const ManifestEntry& e : m.entries())
    if (e.parameter_set_sha256.empty()) natural.insert(e.talker);
  if (natural.empty())
    throw InputError(m.manifest_path().string(), "holds no natural talker's recordings (every row is a synthetic clip)");
  if (natural.size() > 1) {
    std::string names;
    for (const auto& n : natural) names += (names.empty() ? "" : ", ") + n;
    throw InputError(m.manifest_path().string(),
                     "holds several natural talkers (" + names + "); timing needs a set of one talker's recordings");
  }
  return *natural.begin();
}

std::string fixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// The recording's sound at speech.wav's rate, cut or padded with silence to the segments' end so
// that speech.wav and the MP4's audio last exactly as long as the clip.
std::vector<std::int16_t> clip_audio(const fs::path& recording, double duration_s) {
  const std::vector<float> pcm = media::decode_audio(recording, media::AudioFormat{kAudioRate_hz, 1});
  const auto n = static_cast<std::size_t>(std::lround(duration_s * kAudioRate_hz));
  std::vector<std::int16_t> out(std::max<std::size_t>(n, 1), 0);
  for (std::size_t i = 0; i < out.size() && i < pcm.size(); ++i)
    out[i] = static_cast<std::int16_t>(std::lround(std::clamp(pcm[i], -1.0f, 1.0f) * 32767.0f));
  return out;
}

}  // namespace

void NaturalTimingOptions::validate() const {
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0))
    throw OptionError("min_confidence", "must be in [0, 1], got " + std::to_string(min_confidence));
  if (workers < 1 || workers > 16) throw OptionError("workers", "must be 1 to 16, got " + std::to_string(workers));
}

const WordTiming& NaturalTiming::at(const std::string& word) const {
  for (const WordTiming& w : words)
    if (w.word == word) return w;
  throw std::out_of_range("NaturalTiming: no timing for '" + word + "'");
}

NaturalTiming load_natural_timing(const std::vector<std::string>& words, const fs::path& natural_set,
                                  const NaturalTimingOptions& options) {
  options.validate();
  std::error_code ec;
  if (!fs::is_directory(natural_set, ec))
    throw InputError(natural_set.string(), "natural stimulus set (timing source) does not exist");
  if (!fs::is_regular_file(natural_set / StimulusManifest::kFileName, ec))
    throw InputError(natural_set.string(), "no manifest.csv: not a stimulus set (timing source)");
  const StimulusManifest manifest = StimulusManifest::load(natural_set);
  NaturalTiming timing{natural_set, natural_talker(manifest), {}};

  // Every word's recording, checked against the natural set's manifest.
  std::vector<std::string> problems;
  for (const std::string& word : words) {
    const ManifestEntry* e = manifest.find(word, timing.talker);
    if (!e) {
      problems.push_back("no recording of '" + word + "' in the natural set " + natural_set.string() + " (talker '" +
                         timing.talker + "')");
      continue;
    }
    WordTiming w;
    w.word = word;
    w.recording = manifest.clip_path(*e).lexically_normal();
    if (!fs::is_regular_file(w.recording, ec)) {
      problems.push_back(w.recording.string() + ": missing (the natural set's recording of '" + word + "')");
      continue;
    }
    w.recording_sha256 = sha256_file(w.recording);
    if (w.recording_sha256 != e->sha256) {
      problems.push_back(w.recording.string() + ": sha256 is " + w.recording_sha256 + ", " +
                         manifest.manifest_path().string() + " says " + e->sha256 +
                         " (the recording changed after the natural set was made)");
      continue;
    }
    timing.words.push_back(std::move(w));
  }
  bool only_low_confidence = false;  // set while the alignments are checked
  auto refuse_if_any = [&] {
    if (problems.empty()) return;
    std::string message = "timing refused, nothing written:";
    for (const auto& p : problems) message += "\n  " + p;
    if (only_low_confidence) throw LowTimingConfidenceError(natural_set.string(), message);
    throw InputError(natural_set.string(), message);
  };
  refuse_if_any();

  // Read (a video's sound through the ffmpeg program) and align, as `visemelab align` does.
  std::vector<align::AlignItem> items(timing.words.size());
  std::vector<std::string> read_errors(timing.words.size());
  parallel_for(items.size(), options.workers, [&](std::size_t i) {
    try {
      items[i] = {timing.words[i].word, align::read_word_recording(timing.words[i].recording)};
    } catch (const InputError& err) {
      read_errors[i] = err.what();
    }
  });
  for (const auto& err : read_errors)
    if (!err.empty()) problems.push_back(err);
  refuse_if_any();
  align::AlignOptions ao;
  ao.min_confidence = options.min_confidence;
  ao.workers = options.workers;
  const align::Aligner aligner(Lexicon::bundled(), ao);
  const std::vector<align::WordAlignment> aligned = aligner.align(items);
  only_low_confidence = true;
  for (std::size_t i = 0; i < aligned.size(); ++i) {
    const align::WordAlignment& a = aligned[i];
    WordTiming& w = timing.words[i];
    if (a.status != align::AlignStatus::Ok || a.word_confidence < options.min_confidence) {
      only_low_confidence = only_low_confidence && a.status == align::AlignStatus::LowConfidence;
      problems.push_back("'" + w.word + "': alignment of " + w.recording.string() + " refused (" +
                         std::string(align::to_string(a.status)) + ", confidence " + fixed2(a.word_confidence) +
                         ", at least " + fixed2(options.min_confidence) + " needed): " + a.problem);
      continue;
    }
    w.segments = a.segments;
    w.confidence = a.word_confidence;
    w.alignment_csv = align::alignment_csv(a);
    w.alignment_sha256 = sha256_hex(w.alignment_csv);
  }
  refuse_if_any();
  only_low_confidence = false;

  if (options.with_audio) {
    std::vector<std::string> audio_errors(timing.words.size());
    parallel_for(timing.words.size(), options.workers, [&](std::size_t i) {
      WordTiming& w = timing.words[i];
      try {
        w.audio = clip_audio(w.recording, w.segments.back().end_s);
      } catch (const InputError& err) {
        audio_errors[i] = err.what();
      }
    });
    for (const auto& err : audio_errors)
      if (!err.empty()) problems.push_back(err);
    refuse_if_any();
  }
  return timing;
}

}  // namespace vl
