#include "visemelab/stimuli/synthetic_set.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/progress.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/common/worker_pool.hpp"
#include "visemelab/render/clip_metadata.hpp"
#include "visemelab/render/clip_renderer.hpp"
#include "visemelab/render/inside_view.hpp"
#include "visemelab/epg/synthetic_epg.hpp"
#include "visemelab/speech/speech.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/stimuli/natural_timing.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

render::ClipSettings clip_settings(const SyntheticSetOptions& o, const ParameterSet& set) {
  render::ClipSettings s;
  s.width_px = o.width_px;
  s.height_px = o.height_px;
  s.fps = o.fps;
  s.view = render::view_from_name(o.view);
  s.write_frames = o.write_frames;
  s.head.shape = o.head_shape;
  s.lips = o.lips;
  if (s.view == render::View::Top) {
    // The electrodes on this talker's palate, where synthetic EPG puts them (synthesis/epg).
    s.electrodes_mm = epg::electrode_positions_mm(
        head::Head(set, s.head), epg::ElectrodeLayout::load(epg::ElectrodeLayout::bundled_path(o.epg_layout)));
  }
  return s;
}

ManifestEntry entry_for(const render::ClipMetadata& m, const std::string& talker, const std::string& word,
                        const fs::path& out_dir) {
  ManifestEntry e;
  e.word = word;
  e.talker = talker;
  e.clip = fs::path(word) / "clip.mp4";
  e.audio = fs::path(word) / "speech.wav";
  e.sha256 = m.clip_sha256;
  e.duration_s = m.duration_s;
  e.frames = static_cast<int>(m.frames);
  e.fps = m.fps;
  e.parameter_set = m.parameter_set;
  e.parameter_set_sha256 = m.parameter_set_sha256;
  e.software_version = m.software_version;
  if (m.head_sha256) e.head_sha256 = *m.head_sha256;
  if (m.timing) {
    e.timing_set = fs::absolute(m.timing->natural_set).lexically_normal().lexically_relative(
        fs::absolute(out_dir).lexically_normal());
    e.timing_talker = m.timing->talker;
    e.timing_recording_sha256 = m.timing->recording_sha256;
    e.timing_alignment_sha256 = m.timing->alignment_sha256;
  }
  return e;
}

// What clip.json says of a clip timed to `w` (the alignment is written beside it as timing.csv).
render::ClipTiming clip_timing(const NaturalTiming& t, const WordTiming& w) {
  return {t.set_folder.string(), t.talker, w.recording.string(), w.recording_sha256,
          std::string(StimulusManifest::kTimingFileName), w.alignment_sha256, w.confidence};
}

// A clip timed to a recording: as many frames as the recording has at the set's fps
// (round(duration x fps), frame k at k / fps), its sound the recording's or silence.
render::ClipRequest timed_request(const std::string& word, const NaturalTiming& t, const WordTiming& w,
                                  double fps, bool with_audio) {
  render::ClipRequest req;
  req.word = word;
  req.segments = w.segments;
  req.speech = render::silent_speech(word, w.segments);
  req.audio_source = "silence";
  if (with_audio) {
    req.speech.samples = w.audio;
    req.audio_source = "recording";
  }
  req.frames = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(w.segments.back().end_s * fps)));
  req.timing = clip_timing(t, w);
  return req;
}

// An existing clip can be kept when everything that went into it is unchanged and the video
// on disk is still the one it describes.
bool reusable(const fs::path& folder, const std::string& word, const ParameterSet& set, const render::ClipSettings& s,
              const std::optional<render::ClipTiming>& timing, const std::string& audio_source,
              render::ClipMetadata& out) {
  const fs::path json = folder / "clip.json";
  if (!fs::exists(json) || !fs::exists(folder / "clip.mp4") || !fs::exists(folder / "speech.wav")) return false;
  try {
    out = render::read_clip_metadata(json);
  } catch (const InputError&) {
    return false;  // unreadable metadata: render again
  }
  return out.word == word && out.parameter_set_sha256 == set.sha256() && out.fps == s.fps &&
         out.width_px == s.width_px && out.height_px == s.height_px && out.view == render::view_name(s.view) &&
         out.lips == (render::inside_view_of(s.view) ? std::optional(s.lips) : std::nullopt) &&
         out.electrodes == (s.view == render::View::Top ? std::optional(s.electrodes_mm.size()) : std::nullopt) &&
         out.coarticulation_model == s.model && out.software_version == software_version() &&
         (out.frames_written || !s.write_frames) && out.timing == timing &&
         out.head_sha256 == (s.head.shape ? std::optional<std::string>(s.head.shape->sha256) : std::nullopt) &&
         (!timing || out.audio_source == audio_source) && sha256_file(folder / "clip.mp4") == out.clip_sha256 &&
         (!timing || (fs::exists(folder / StimulusManifest::kTimingFileName) &&
                      sha256_file(folder / StimulusManifest::kTimingFileName) == timing->alignment_sha256));
}

}  // namespace

void SyntheticSetOptions::validate() const {
  const auto side_ok = [](int px) { return px >= 16 && px <= 4096 && px % 2 == 0; };
  if (!side_ok(width_px))
    throw OptionError("width_px", "must be even and between 16 and 4096 (H.264 with yuv420p), got " + std::to_string(width_px));
  if (!side_ok(height_px))
    throw OptionError("height_px", "must be even and between 16 and 4096 (H.264 with yuv420p), got " + std::to_string(height_px));
  if (!(fps > 0 && fps <= 240)) throw OptionError("fps", "must be in (0, 240], got " + std::to_string(fps));
  render::view_from_name(view);
  if (workers < 1 || workers > 16) throw OptionError("workers", "must be 1 to 16, got " + std::to_string(workers));
  if (audio_from_recording && timing_from.empty())
    throw OptionError("audio_from_recording",
                      "needs a natural set to time the clips to (the sound is that of the recording a clip is timed to)");
  if (!(timing_min_confidence >= 0.0 && timing_min_confidence <= 1.0))
    throw OptionError("timing_min_confidence", "must be in [0, 1], got " + std::to_string(timing_min_confidence));
}

SyntheticSetReport build_synthetic_set(const std::vector<std::string>& words, const TalkerSpec& talker,
                                       const SyntheticSetOptions& options, const fs::path& out_dir) {
  options.validate();
  talker.validate();
  if (talker.kind != TalkerKind::Synthetic)
    throw std::invalid_argument("build_synthetic_set: talker '" + talker.name + "' is not synthetic");
  const Stopwatch watch;
  const ParameterSet set = ParameterSet::load(talker.source);
  const render::ClipSettings settings = clip_settings(options, set);
  const Lexicon& lexicon = Lexicon::bundled();
  // The natural talker's timing, every word checked before anything is written.
  std::optional<NaturalTiming> timing;
  if (!options.timing_from.empty()) {
    NaturalTimingOptions to;
    to.min_confidence = options.timing_min_confidence;
    to.with_audio = options.audio_from_recording;
    to.workers = options.workers;
    timing = load_natural_timing(words, options.timing_from, to);
  }
  const double timing_wall_s = timing ? watch.elapsed_s() : 0.0;
  const std::string timed_audio = options.audio_from_recording ? "recording" : "silence";

  StimulusManifest manifest = fs::exists(out_dir / StimulusManifest::kFileName) ? StimulusManifest::load(out_dir)
                                                                               : StimulusManifest(out_dir);
  // Start this talker's rows afresh: rows of words that left the list must not survive.
  StimulusManifest current(out_dir);
  for (const auto& e : manifest.entries())
    if (e.talker != talker.name) current.add(e);

  SyntheticSetReport report;
  std::mutex mutex;  // guards current, report
  std::vector<std::string> todo;
  for (const auto& w : words) {
    render::ClipMetadata m;
    const std::optional<render::ClipTiming> expected =
        timing ? std::optional(clip_timing(*timing, timing->at(w))) : std::nullopt;
    if (reusable(out_dir / w, w, set, settings, expected, timed_audio, m)) {
      current.add(entry_for(m, talker.name, w, out_dir));
      ++report.reused;
      report.clips_duration_s += m.duration_s;
    } else {
      todo.push_back(w);
    }
  }
  fs::create_directories(out_dir);
  current.save();

  StderrProgress progress("stimuli " + talker.name, todo.size(), options.quiet);
  // One renderer per worker, made and destroyed on the worker's thread (its OpenGL context is
  // current there only). llvmpipe's rasteriser threads belong to its screen, which every
  // context of the process shares: forcing LP_NUM_THREADS=1 "per worker" serialised both
  // workers on one thread (measured: 119% CPU, 12.9 s for 18 words, against 182% and 8.4 s
  // with the default).
  if (!todo.empty()) {
    run_workers(options.workers, todo.size(), [&](const NextItem& next) {
      render::ClipRenderer renderer(set, settings);
      while (const auto i = next()) {
        const std::string& word = todo[*i];
        render::ClipRequest req;
        if (timing) {
          const WordTiming& w = timing->at(word);
          req = timed_request(word, *timing, w, options.fps, options.audio_from_recording);
          fs::create_directories(out_dir / word);
          write_file_atomically(out_dir / word / StimulusManifest::kTimingFileName, w.alignment_csv);
        } else {
          fs::remove(out_dir / word / StimulusManifest::kTimingFileName);  // left by an earlier timed clip
          Speech speech = synthesize_word(word, &lexicon);
          req = render::ClipRequest{word, to_segments(speech), speech, "espeak-ng"};
        }
        render::ClipResult r = renderer.render(req, out_dir / word);
        render::ClipMetadata m = render::read_clip_metadata(out_dir / word / "clip.json");
        {
          std::lock_guard lock(mutex);
          current.add(entry_for(m, talker.name, word, out_dir));
          current.save();
          ++report.rendered;
          report.frames += r.frames;
          report.clips_duration_s += m.duration_s;
        }
        progress.step(word);
      }
    });
  }
  progress.finish();
  report.wall_s = watch.elapsed_s();
  report.timing_wall_s = timing_wall_s;
  return report;
}

}  // namespace vl
