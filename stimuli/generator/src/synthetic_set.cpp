#include "visemelab/stimuli/synthetic_set.hpp"

#include <mutex>
#include <stdexcept>

#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/progress.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/common/worker_pool.hpp"
#include "visemelab/render/clip_metadata.hpp"
#include "visemelab/render/clip_renderer.hpp"
#include "visemelab/speech/speech.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

render::ClipSettings clip_settings(const SyntheticSetOptions& o) {
  render::ClipSettings s;
  s.width_px = o.width_px;
  s.height_px = o.height_px;
  s.fps = o.fps;
  s.view = render::view_from_name(o.view);
  s.write_frames = o.write_frames;
  return s;
}

ManifestEntry entry_for(const render::ClipMetadata& m, const std::string& talker, const std::string& word) {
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
  return e;
}

// An existing clip can be kept when everything that went into it is unchanged and the video
// on disk is still the one it describes.
bool reusable(const fs::path& folder, const std::string& word, const ParameterSet& set, const render::ClipSettings& s,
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
         out.coarticulation_model == s.model && out.software_version == software_version() &&
         (out.frames_written || !s.write_frames) && sha256_file(folder / "clip.mp4") == out.clip_sha256;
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
}

SyntheticSetReport build_synthetic_set(const std::vector<std::string>& words, const TalkerSpec& talker,
                                       const SyntheticSetOptions& options, const fs::path& out_dir) {
  options.validate();
  talker.validate();
  if (talker.kind != TalkerKind::Synthetic)
    throw std::invalid_argument("build_synthetic_set: talker '" + talker.name + "' is not synthetic");
  const Stopwatch watch;
  const ParameterSet set = ParameterSet::load(talker.source);
  const render::ClipSettings settings = clip_settings(options);
  const Lexicon& lexicon = Lexicon::bundled();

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
    if (reusable(out_dir / w, w, set, settings, m)) {
      current.add(entry_for(m, talker.name, w));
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
        Speech speech = synthesize_word(word, &lexicon);
        render::ClipRequest req{word, to_segments(speech), speech, "espeak-ng"};
        render::ClipResult r = renderer.render(req, out_dir / word);
        render::ClipMetadata m = render::read_clip_metadata(out_dir / word / "clip.json");
        {
          std::lock_guard lock(mutex);
          current.add(entry_for(m, talker.name, word));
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
  return report;
}

}  // namespace vl
