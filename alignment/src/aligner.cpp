#include "visemelab/alignment/aligner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "boundary_refinement.hpp"
#include "visemelab/alignment/dtw.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/worker_pool.hpp"
#include "visemelab/speech/alignment.hpp"
#include "visemelab/speech/speech.hpp"

namespace vl::align {

const std::vector<std::string>& default_cohort() {
  // One or two words per viseme class of the default map, with vowels from all corners of the
  // vowel space, so that any word is clearly unlike most of them.
  static const std::vector<std::string> words{"bat", "fish", "moon", "shoe", "thick", "rag", "lid", "wave",
                                              "yes", "jog",  "cheek", "zoo", "gum",  "hive", "nap", "dot"};
  return words;
}

void AlignOptions::validate() const {
  if (!(min_confidence >= 0 && min_confidence <= 1)) throw OptionError("min_confidence", "must be in [0, 1]");
  if (!(min_length_ratio > 0 && min_length_ratio < 1)) throw OptionError("min_length_ratio", "must be in (0, 1)");
  if (!(silence_dbfs < 0)) throw OptionError("silence_dbfs", "must be < 0 dBFS");
  if (!(speech_range_db > 0 && speech_range_db < mfcc.floor_db))
    throw OptionError("speech_range_db", "must be > 0 and below mfcc.floor_db");
  if (cohort.size() < 4) throw OptionError("cohort", "needs at least 4 words");
  if (workers < 1) throw OptionError("workers", "must be at least 1");
  if (!(initial_closure_s >= 0 && initial_closure_s <= 0.2)) throw OptionError("initial_closure_s", "must be in [0, 0.2] s");
  if (max_slope < 1 || max_slope > 4) throw OptionError("max_slope", "must be 1 to 4");
}

std::string_view to_string(AlignStatus status) {
  switch (status) {
    case AlignStatus::Ok: return "ok";
    case AlignStatus::Silent: return "silent";
    case AlignStatus::TooShort: return "too_short";
    case AlignStatus::LowConfidence: return "low_confidence";
  }
  return "?";
}

struct Aligner::Reference {
  std::string word;
  Segments segments;  ///< espeak-ng's timing of the lexicon pronunciation, with sil at both ends
  std::vector<Phoneme> phonemes;
  Features features;
};

namespace {

std::vector<float> to_float(const std::vector<std::int16_t>& pcm) {
  std::vector<float> out(pcm.size());
  for (std::size_t i = 0; i < pcm.size(); ++i) out[i] = static_cast<float>(pcm[i]) / 32768.0f;
  return out;
}

// Loudest 10 ms block, dBFS (a full-scale sine is -3 dBFS).
double peak_block_dbfs(const Recording& r) {
  const std::size_t block = std::max<std::size_t>(1, static_cast<std::size_t>(r.sample_rate_hz / 100));
  double best = 0.0;
  for (std::size_t at = 0; at < r.samples.size(); at += block) {
    double sum = 0.0;
    const std::size_t end = std::min(r.samples.size(), at + block);
    for (std::size_t i = at; i < end; ++i) sum += static_cast<double>(r.samples[i]) * r.samples[i];
    best = std::max(best, sum / static_cast<double>(end - at));
  }
  return 10.0 * std::log10(best + 1e-30);
}

// The first and last frames within range_db of the loudest (none in a silent recording, whose
// every frame is at the floor).
std::optional<std::pair<std::size_t, std::size_t>> speech_frames(const Features& f, double range_db) {
  std::size_t first = f.frames(), last = 0;
  for (std::size_t k = 0; k < f.frames(); ++k)
    if (f.energy_db[k] > -range_db) {
      first = std::min(first, k);
      last = k;
    }
  if (first > last) return std::nullopt;
  return std::make_pair(first, last);
}

// Seconds from the first to the last speech frame.
double speech_span_s(const Features& f, double range_db) {
  const auto span = speech_frames(f, range_db);
  return span ? static_cast<double>(span->second - span->first + 1) * f.hop_s : 0.0;
}

constexpr double kWindowMargin_s = 0.3;
// Confidence 1 when the named word's distance is at most 0.8 times the best other word's, 0 at
// 1.3 times or more. Measured on Festival's voice (alignment_festival_test): correct words have
// a ratio of 0.95 in the median and 1.1 at the 90th percentile, the wrong list word 1.28 in the
// median and 1.08 at the 10th percentile.
constexpr double kRatioCertain = 0.8;
constexpr double kRatioRejected = 1.3;
// A cohort word within this weighted edit distance of the named word (alignment.hpp: one
// substitution of a different class or two near ones, e.g. "bat" for "bad") is nearly the same
// word and does not compete; the word itself (distance 0) never does.
constexpr double kNearWordCost = 1.0;

// Frames [lo, hi) of the recording: from margin_s before its first speech frame to margin_s
// after its last (all of it when it has no speech).
std::pair<std::size_t, std::size_t> speech_window(const Features& f, double range_db, double margin_s) {
  const auto span = speech_frames(f, range_db);
  if (!span) return {0, f.frames()};
  const std::size_t margin = static_cast<std::size_t>(std::lround(margin_s / f.hop_s));
  return {span->first > margin ? span->first - margin : 0, std::min(f.frames(), span->second + margin + 1)};
}

Features slice(const Features& f, std::size_t lo, std::size_t hi) {
  Features out;
  out.dims = f.dims;
  out.hop_s = f.hop_s;
  out.values.assign(f.values.begin() + static_cast<std::ptrdiff_t>(lo * f.dims),
                    f.values.begin() + static_cast<std::ptrdiff_t>(hi * f.dims));
  out.energy_db.assign(f.energy_db.begin() + static_cast<std::ptrdiff_t>(lo), f.energy_db.begin() + static_cast<std::ptrdiff_t>(hi));
  return out;
}

// A path found on frames [lo, ...) of a recording of `frames` frames, in the whole recording's
// frame numbers; the distances outside the window repeat the window's edge values.
void place(DtwResult& r, std::size_t lo, std::size_t frames) {
  for (auto& cell : r.path) cell.second += static_cast<std::uint32_t>(lo);
  std::vector<float> full(frames);
  for (std::size_t k = 0; k < frames; ++k) {
    const std::size_t at = std::clamp<std::size_t>(k, lo, lo + r.distance_at_b.size() - 1) - lo;
    full[k] = r.distance_at_b[at];
  }
  r.distance_at_b = std::move(full);
}

// Mean of per-frame distances over the frames whose centres lie in [start_s, end_s) (the nearest
// frame when none does).
double mean_over(const std::vector<float>& d, double hop_s, double start_s, double end_s) {
  std::size_t lo = static_cast<std::size_t>(std::ceil(start_s / hop_s - 1e-9));
  std::size_t hi = static_cast<std::size_t>(std::ceil(end_s / hop_s - 1e-9));
  lo = std::min(lo, d.size() - 1);
  hi = std::clamp(hi, lo + 1, d.size());
  double sum = 0.0;
  for (std::size_t k = lo; k < hi; ++k) sum += d[k];
  return sum / static_cast<double>(hi - lo);
}

// The reference's boundaries carried into the recording along the path, kept strictly increasing
// (at least min_gap_s apart) and inside (0, duration_s).
Segments carry_boundaries(const Segments& ref, const DtwResult& path, double ref_hop_s, double rec_hop_s,
                          double duration_s) {
  const std::size_t n = path.path.back().first + 1;
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  for (const auto& [i, j] : path.path) {
    sum[i] += j;
    ++count[i];
  }
  auto at = [&](double ref_s) {
    const double x = std::clamp(ref_s / ref_hop_s, 0.0, static_cast<double>(n - 1));
    const std::size_t lo = static_cast<std::size_t>(x), hi = std::min(lo + 1, n - 1);
    const double a = sum[lo] / count[lo], b = sum[hi] / count[hi];
    return (a + (x - static_cast<double>(lo)) * (b - a)) * rec_hop_s;
  };
  const std::size_t k = ref.size();
  std::vector<double> edge(k + 1);
  edge[0] = 0.0;
  edge[k] = duration_s;
  for (std::size_t s = 1; s < k; ++s) edge[s] = at(ref[s].start_s);
  const double min_gap_s = std::min(0.005, duration_s / static_cast<double>(k + 1));
  for (std::size_t s = 1; s < k; ++s) edge[s] = std::max(edge[s], edge[s - 1] + min_gap_s);
  for (std::size_t s = k - 1; s >= 1; --s) edge[s] = std::min(edge[s], edge[s + 1] - min_gap_s);
  Segments out(k);
  for (std::size_t s = 0; s < k; ++s) out[s] = {ref[s].phoneme, edge[s], edge[s + 1]};
  return out;
}

bool is_one_of(Phoneme p, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (p == *phoneme_from_arpabet(n)) return true;
  return false;
}

bool is_stop(Phoneme p) { return is_one_of(p, {"p", "t", "k", "b", "d", "g", "ch", "jh"}); }

// espeak-ng's phoneme events place a stop (and an affricate) at its release: the silent closure
// before it, digital silence in espeak's audio, is counted in the phoneme before (in "cheap",
// 0.379-0.418 s is silent and iy ends at 0.418 where p's burst begins). Phonetic labelling
// (TIMIT, Festival's diphone labels, Praat aligners) counts the closure in the stop. So a stop
// inside the word starts where that silence starts; the phoneme before keeps at least
// kMinKept_s. A word-initial stop's closure is not audible and stays where espeak puts it.
Segments stops_with_their_closures(Segments segs, const Speech& speech) {
  constexpr int kSilentLsb = 2;          // |sample| at most this is espeak's silence
  constexpr double kReach_s = 0.002;     // the silence must end this close to the stop's start
  constexpr double kMinKept_s = 0.010;
  const double rate = speech.sample_rate_hz;
  for (std::size_t s = 2; s + 1 < segs.size(); ++s) {
    if (!is_stop(segs[s].phoneme)) continue;
    std::ptrdiff_t at = std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(std::lround(segs[s].start_s * rate)),
                                                 static_cast<std::ptrdiff_t>(speech.samples.size()) - 1);
    const std::ptrdiff_t reach = static_cast<std::ptrdiff_t>(kReach_s * rate);
    std::ptrdiff_t end = at;
    while (end > at - reach && end > 0 && std::abs(speech.samples[static_cast<std::size_t>(end)]) > kSilentLsb) --end;
    std::ptrdiff_t start = end;
    while (start > 0 && std::abs(speech.samples[static_cast<std::size_t>(start - 1)]) <= kSilentLsb) --start;
    if (end - start < static_cast<std::ptrdiff_t>(0.005 * rate)) continue;  // no closure silence
    const double closure_s = std::max(static_cast<double>(start) / rate, segs[s - 1].start_s + kMinKept_s);
    if (closure_s < segs[s].start_s) segs[s - 1].end_s = segs[s].start_s = closure_s;
  }
  return segs;
}

}  // namespace

Aligner::Aligner(const Lexicon& lexicon, AlignOptions options) : lexicon_(lexicon), options_(std::move(options)) {
  options_.validate();
  const std::vector<Speech> speech = synthesize_words(options_.cohort, &lexicon_);
  for (const Speech& s : speech) {
    if (!s.from_lexicon) throw OptionError("cohort", "'" + s.text + "' is not in the lexicon");
    cohort_.push_back(std::make_unique<Reference>(reference(s)));
  }
}

Aligner::~Aligner() = default;

Aligner::Reference Aligner::reference(const Speech& speech) const {
  Reference ref;
  ref.word = Lexicon::normalise(speech.text);
  ref.phonemes = speech.phoneme_string();
  ref.features = extractor(speech.sample_rate_hz).compute(to_float(speech.samples));
  ref.segments = stops_with_their_closures(to_segments(speech), speech);
  // espeak-ng's events put a sonorant-vowel boundary at the glide's end ("let": l ends at
  // 0.260 s, the spectrum changes fastest at 0.235 s; "moon": m ends at 0.277 s, the release is
  // at 0.24 s); carried as it was, l/m before a vowel came out 35-80 ms late against Festival.
  ref.segments = sonorants_end_mid_glide(ref.segments, ref.features);
  return ref;
}

const MfccExtractor& Aligner::extractor(int sample_rate_hz) const {
  static std::mutex m;
  std::lock_guard lock(m);
  auto& e = extractors_[sample_rate_hz];
  if (!e) e = std::make_unique<MfccExtractor>(sample_rate_hz, options_.mfcc);
  return *e;
}

std::vector<WordAlignment> Aligner::align(const std::vector<AlignItem>& items) const {
  std::vector<std::string> words;
  for (const AlignItem& item : items) {
    if (!lexicon_.contains(item.word))
      throw InputError(item.word, "not in the lexicon (" + lexicon_.path().string() +
                                      "); alignment needs the lexicon's pronunciation");
    words.push_back(item.word);
  }
  const std::vector<Speech> speech = synthesize_words(words, &lexicon_);
  std::vector<WordAlignment> out(items.size());
  parallel_for(items.size(), options_.workers, [&](std::size_t i) {
    out[i] = align_one(reference(speech[i]), items[i].word, items[i].recording);
  });
  return out;
}

WordAlignment Aligner::align(const std::string& word, const Recording& recording) const {
  return std::move(align({AlignItem{word, recording}}).front());
}

WordAlignment Aligner::align_one(const Reference& ref, const std::string& word, const Recording& rec) const {
  WordAlignment a;
  a.word = word;
  a.recording = rec.source;
  for (std::size_t s = 1; s + 1 < ref.segments.size(); ++s) a.phonemes.push_back(ref.segments[s].phoneme);
  const Features f = extractor(rec.sample_rate_hz).compute(rec.samples);
  // The recording's speech with as much silence around it as the reference has (a natural
  // recording may hold seconds of silence, which the slope constraint could not absorb).
  const auto [lo, hi] = speech_window(f, options_.speech_range_db, kWindowMargin_s);
  const Features part = slice(f, lo, hi);
  // A recording more than max_slope times shorter or longer than the reference has no
  // constrained path; it is warped without the constraint (and flagged too_short if short).
  DtwResult warp = dtw(ref.features, part, options_.max_slope);
  if (warp.path.empty()) warp = dtw(ref.features, part, 1);
  place(warp, lo, f.frames());
  a.segments = carry_boundaries(ref.segments, warp, ref.features.hop_s, f.hop_s, rec.duration_s());
  // The path carries a sonorant-vowel boundary only roughly (the two voices' glides differ: an
  // /l/ before a vowel came out 70-130 ms late against Festival), so the recording's own
  // fastest spectral change within the consonant as aligned places it, as on the reference.
  a.segments = sonorants_end_mid_glide(a.segments, f);
  // A word-initial stop's closure is silent, so nothing marks its start: it is put
  // initial_closure_s before the first sound, as phonetic labelling counts the closure in the
  // stop (see stops_with_their_closures).
  if (is_stop(a.segments[1].phoneme)) {
    const double closure_s = std::min(options_.initial_closure_s, a.segments[0].duration_s() - 0.005);
    if (closure_s > 0) a.segments[0].end_s = a.segments[1].start_s -= closure_s;
  }

  // Cohort normalisation: each other word warped against the same recording; how much better
  // the named word fits a stretch of frames than the best-fitting other word, as the ratio of
  // their mean frame distances, mapped linearly from kRatioCertain (or less) = 1 to
  // kRatioRejected (or more) = 0.
  std::vector<DtwResult> others;
  for (const auto& c : cohort_)
    if (alignment_cost(c->phonemes, a.phonemes) > kNearWordCost) {
      others.push_back(dtw(c->features, part, options_.max_slope));
      if (!others.back().path.empty()) place(others.back(), lo, f.frames());
    }
  auto confidence_over = [&](double start_s, double end_s) {
    const double mine = mean_over(warp.distance_at_b, f.hop_s, start_s, end_s);
    double best_other = std::numeric_limits<double>::infinity();
    for (const DtwResult& o : others)  // a word with no path does not compete
      if (!o.path.empty()) best_other = std::min(best_other, mean_over(o.distance_at_b, f.hop_s, start_s, end_s));
    const double ratio = mine / std::max(best_other, 1e-9);
    return std::clamp((kRatioRejected - ratio) / (kRatioRejected - kRatioCertain), 0.0, 1.0);
  };
  a.word_confidence = confidence_over(a.segments[1].start_s, a.segments[a.segments.size() - 2].end_s);
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    const bool sil = s == 0 || s + 1 == a.segments.size();
    a.confidence.push_back(sil ? a.word_confidence : confidence_over(a.segments[s].start_s, a.segments[s].end_s));
  }

  const double peak = peak_block_dbfs(rec);
  const double speech_s = speech_span_s(f, options_.speech_range_db);
  const double reference_s = ref.segments[ref.segments.size() - 2].end_s - ref.segments[1].start_s;
  auto fixed2 = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return std::string(buf);
  };
  if (peak < options_.silence_dbfs) {
    a.status = AlignStatus::Silent;
    a.problem = "silent: the loudest 10 ms is " + fixed2(peak) + " dBFS (below " + fixed2(options_.silence_dbfs) +
                "); no speech to align";
  } else if (speech_s < options_.min_length_ratio * reference_s) {
    a.status = AlignStatus::TooShort;
    a.problem = "too short: " + fixed2(speech_s) + " s of speech for '" + word + "', whose phonemes take " +
                fixed2(reference_s) + " s in espeak-ng (less than " + fixed2(options_.min_length_ratio) +
                " of it); not a recording of the whole word";
  } else if (a.word_confidence < options_.min_confidence) {
    a.status = AlignStatus::LowConfidence;
    a.problem = "low confidence " + fixed2(a.word_confidence) + " (below " + fixed2(options_.min_confidence) +
                "): another word fits the recording about as well as '" + word + "' or better; the wrong word or noise?";
  }
  if (a.status == AlignStatus::Silent || a.status == AlignStatus::TooShort) {
    a.word_confidence = 0.0;
    std::fill(a.confidence.begin(), a.confidence.end(), 0.0);
  }
  return a;
}

}  // namespace vl::align
