#include "visemelab/features/observe_sets.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/common/progress.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/common/worker_pool.hpp"
#include "visemelab/features/dct_features.hpp"
#include "visemelab/features/lip_geometry.hpp"
#include "visemelab/features/mouth_roi.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/render/clip_metadata.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/synthesis/tracks.hpp"

namespace vl::features {
namespace {

namespace fs = std::filesystem;

struct Item {
  std::string talker, word, sha256;
  fs::path clip, folder;  ///< folder: the synthetic clip's folder (clip.json, tracks.csv)
};

struct Talker {
  TalkerFeatures info;
  std::optional<ParameterSet> set;          ///< synthetic
  std::unique_ptr<head::Head> head;         ///< synthetic
  render::View view = render::View::Front;  ///< synthetic
};

// The parameter set a synthetic clip was rendered with: clip.json's parameter_set_path, else the
// manifest's parameter_set (as given, or relative to the set's folder or the data folder),
// whichever has the recorded SHA-256.
ParameterSet find_parameter_set(const render::ClipMetadata& m, const ManifestEntry& e, const fs::path& json,
                                const fs::path& set_dir) {
  std::vector<fs::path> tried = {m.parameter_set_path, e.parameter_set, set_dir / e.parameter_set,
                                 data_path(e.parameter_set)};
  for (const auto& p : tried) {
    if (p.empty() || !fs::is_regular_file(p)) continue;
    if (sha256_file(p) == m.parameter_set_sha256) return ParameterSet::load(p);
  }
  throw InputError(json.string(), "parameter_set_path: no file with the recorded parameter_set_sha256 " +
                                      m.parameter_set_sha256 + " at '" + m.parameter_set_path + "' or '" +
                                      e.parameter_set + "': observe needs the set the clip was rendered with");
}

// Frame k's parameter values in the set's order from the clip's tracks.csv.
std::vector<std::vector<double>> values_per_frame(const Tracks& t, const ParameterSet& set, const fs::path& path) {
  std::vector<std::size_t> column(set.parameter_count());
  for (std::size_t k = 0; k < set.parameter_count(); ++k) {
    const auto c = t.column_of(set.parameters()[k].name);
    if (!c) throw InputError(path.string(), "no column '" + set.parameters()[k].name + "' of the clip's parameter set");
    column[k] = *c;
  }
  std::vector<std::vector<double>> out(t.frames(), std::vector<double>(column.size()));
  for (std::size_t f = 0; f < t.frames(); ++f)
    for (std::size_t k = 0; k < column.size(); ++k) out[f][k] = t.value(f, column[k]);
  return out;
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// A frame with the region outlined, beside the region enlarged twice.
render::Image roi_picture(media::RgbFrameView frame, const MouthRoi& r) {
  const int zoom = 2;
  render::Image out(frame.width + zoom * r.width_px, std::max(frame.height, zoom * r.height_px));
  for (int y = 0; y < frame.height; ++y)
    std::copy_n(frame.pixels + static_cast<std::size_t>(y) * frame.width * 3, frame.width * 3, out.pixel(0, y));
  for (int y = 0; y < zoom * r.height_px; ++y)
    for (int x = 0; x < zoom * r.width_px; ++x)
      std::copy_n(frame.pixels + (static_cast<std::size_t>(r.y_px + y / zoom) * frame.width + r.x_px + x / zoom) * 3, 3,
                  out.pixel(frame.width + x, y));
  auto mark = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return;
    std::uint8_t* p = out.pixel(x, y);
    p[0] = 255, p[1] = 230, p[2] = 0;
  };
  for (int t = 0; t < 2; ++t) {
    for (int x = r.x_px - 2; x < r.x_px + r.width_px + 2; ++x) mark(x, r.y_px - 1 - t), mark(x, r.y_px + r.height_px + t);
    for (int y = r.y_px - 2; y < r.y_px + r.height_px + 2; ++y) mark(r.x_px - 1 - t, y), mark(r.x_px + r.width_px + t, y);
  }
  return out;
}

}  // namespace

void ObserveOptions::validate() const {
  if (workers < 1 || workers > 16) throw OptionError("workers", "must be 1 to 16, got " + std::to_string(workers));
  for (const auto& [name, r] : video_rois)
    if (r.width_px < 8 || r.height_px < 8 || r.x_px < 0 || r.y_px < 0)
      throw OptionError("video_rois", "talker '" + name + "': a region needs x, y >= 0 and at least 8x8 pixels");
  if (default_video_roi && (default_video_roi->width_px < 8 || default_video_roi->height_px < 8 ||
                            default_video_roi->x_px < 0 || default_video_roi->y_px < 0))
    throw OptionError("video_rois", "a region needs x, y >= 0 and at least 8x8 pixels");
}

Observation observe_sets(const std::vector<fs::path>& set_dirs, const ObserveOptions& options) {
  options.validate();
  if (set_dirs.empty()) throw OptionError("set_dirs", "give at least one stimulus set");
  const Stopwatch watch;
  Observation obs;
  VisibleFeatures& f = obs.features;
  f.software_version = software_version();
  const DctFeatures dct;
  f.appearance_method = DctFeatures::method();
  f.appearance_names = dct.names();

  std::vector<Item> items;
  std::map<std::string, Talker> talkers;
  for (const auto& dir : set_dirs) {
    const StimulusManifest manifest = StimulusManifest::load(dir);
    f.sets.push_back({dir.string(), sha256_file(manifest.manifest_path())});
    for (const ManifestEntry& e : manifest.entries()) {
      for (const auto& it : items)
        if (it.talker == e.talker && it.word == e.word)
          throw InputError(manifest.manifest_path().string(), "clip (" + e.word + ", " + e.talker +
                                                                   ") is also in another set given: " + it.clip.string());
      Item item{e.talker, e.word, e.sha256, manifest.clip_path(e), {}};
      const fs::path json = item.clip.parent_path() / "clip.json";
      const bool synthetic = !e.parameter_set.empty();  // the manifest names the set of a synthetic clip
      if (synthetic && !fs::exists(json))
        throw InputError(json.string(), "missing: a synthetic clip's folder needs its clip.json (its camera and "
                                        "parameter set give the mouth region)");
      Talker& t = talkers[e.talker];
      if (t.info.talker.empty()) {
        t.info.talker = e.talker;
        t.info.kind = synthetic ? "synthetic" : "video";
      } else if ((t.info.kind == "synthetic") != synthetic) {
        throw InputError(manifest.manifest_path().string(), "talker '" + e.talker + "' has synthetic and video clips");
      }
      if (synthetic) {
        item.folder = item.clip.parent_path();
        const render::ClipMetadata m = render::read_clip_metadata(json);
        // The mouth region and lip geometry come from the canonical head; a clip drawn with a
        // reshaped talker's head (formats.md §15) would be measured on the wrong face.
        if (m.head_sha256)
          throw InputError(json.string(), "was drawn with a reshaped talker's head (head_sha256 " + *m.head_sha256 +
                                              "): its mouth region and lip geometry are not the canonical head's, which is "
                                              "all this measures synthetic clips with");
        if (!t.set) {
          t.set = find_parameter_set(m, e, json, dir);
          t.view = render::view_from_name(m.view);
          t.info.frame_width_px = m.width_px;
          t.info.frame_height_px = m.height_px;
          t.head = std::make_unique<head::Head>(*t.set);
          t.info.mouth_roi = synthetic_mouth_roi(*t.head, t.view, m.width_px, m.height_px);
          t.info.roi_source = "synthetic head: the neutral lips' extent widened by 0.1 and extended down 0.35, up 0.08 "
                              "of the mouth's width, projected with the clip's camera (" + m.view + ", " +
                              std::to_string(m.width_px) + "x" + std::to_string(m.height_px) + "); parameter set " +
                              t.set->name() + " " + t.set->sha256();
        } else if (m.parameter_set_sha256 != t.set->sha256() || m.view != render::view_name(t.view) ||
                   m.width_px != t.info.frame_width_px || m.height_px != t.info.frame_height_px) {
          throw InputError(json.string(), "parameter set, view or size differs from talker '" + e.talker +
                                              "''s other clips (one mouth region per talker)");
        }
      }
      items.push_back(std::move(item));
    }
  }
  for (auto& [name, t] : talkers) {
    if (t.info.kind != "video") continue;
    const auto it = options.video_rois.find(name);
    if (it == options.video_rois.end() && !options.default_video_roi)
      throw OptionError("video_rois", "video talker '" + name + "' needs a mouth region (x,y,width,height in pixels)");
    t.info.mouth_roi = it != options.video_rois.end() ? it->second : *options.default_video_roi;
    t.info.roi_source = "given";
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return std::tie(a.talker, a.word) < std::tie(b.talker, b.word);
  });

  std::vector<ClipFeatures> clips(items.size());
  std::mutex mutex;  // guards talkers' video frame sizes
  StderrProgress progress("observe", items.size(), options.quiet);
  run_workers(options.workers, items.size(), [&](const NextItem& next) {
    std::map<std::string, std::unique_ptr<LipGeometry>> geometry;  // per synthetic talker, this thread's GL
    while (const auto i = next()) {
      const Item& item = items[*i];
      Talker& t = talkers.at(item.talker);
      if (!fs::exists(item.clip)) throw InputError(item.clip.string(), "missing (listed in the set's manifest)");
      if (const std::string h = sha256_file(item.clip); h != item.sha256)
        throw InputError(item.clip.string(), "sha256 is " + h + ", manifest says " + item.sha256);
      const media::DecodedClip decoded = media::decode_clip(item.clip, nullptr);
      {
        std::lock_guard lock(mutex);
        if (t.info.frame_width_px == 0) t.info.frame_width_px = decoded.width, t.info.frame_height_px = decoded.height;
        if (decoded.width != t.info.frame_width_px || decoded.height != t.info.frame_height_px)
          throw InputError(item.clip.string(), "frames are " + std::to_string(decoded.width) + "x" +
                                                   std::to_string(decoded.height) + ", talker '" + item.talker +
                                                   "''s other clips " + std::to_string(t.info.frame_width_px) + "x" +
                                                   std::to_string(t.info.frame_height_px) + " (one mouth region per talker)");
      }
      check_roi_in_frame(t.info.mouth_roi, decoded.width, decoded.height, "video_rois");
      ClipFeatures& c = clips[*i];
      c.talker = item.talker;
      c.word = item.word;
      c.clip_sha256 = item.sha256;
      c.fps = decoded.fps;
      for (std::size_t k = 0; k < decoded.frames.size(); ++k) c.appearance.push_back(dct.of(decoded.frame(k), t.info.mouth_roi));
      if (options.geometry && t.set) {
        const fs::path tracks_path = item.folder / "tracks.csv";
        const auto values = values_per_frame(read_tracks_csv(tracks_path), *t.set, tracks_path);
        if (values.size() != decoded.frames.size())
          throw InputError(tracks_path.string(), std::to_string(values.size()) + " rows, but the clip has " +
                                                     std::to_string(decoded.frames.size()) + " frames");
        auto& g = geometry[item.talker];
        if (!g) g = std::make_unique<LipGeometry>(*t.head, t.view, t.info.frame_width_px, t.info.frame_height_px, t.info.mouth_roi);
        for (const auto& v : values) c.geometry.push_back(g->measure(v));
      }
      progress.step(item.talker + "/" + item.word);
    }
  });
  progress.finish();
  f.clips = std::move(clips);
  if (options.geometry && std::any_of(talkers.begin(), talkers.end(), [](const auto& t) { return t.second.set.has_value(); }))
    f.geometry_names = geometry_column_names();
  for (auto& [name, t] : talkers) f.talkers.push_back(t.info);
  for (const auto& c : f.clips) obs.frames += c.frames();

  // Pictures: per talker, its first clip at the frame farthest (in features) from the first.
  for (const auto& t : f.talkers) {
    const auto it = std::find_if(f.clips.begin(), f.clips.end(), [&](const ClipFeatures& c) { return c.talker == t.talker; });
    if (it == f.clips.end()) continue;
    std::size_t best = 0;
    for (std::size_t k = 1; k < it->frames(); ++k)
      if (distance(it->appearance[k], it->appearance[0]) > distance(it->appearance[best], it->appearance[0])) best = k;
    const auto item = std::find_if(items.begin(), items.end(), [&](const Item& x) { return x.talker == t.talker && x.word == it->word; });
    const media::DecodedClip decoded = media::decode_clip(item->clip, nullptr);
    obs.roi_pictures[t.talker] = roi_picture(decoded.frame(best), t.mouth_roi);
  }
  obs.wall_s = watch.elapsed_s();
  return obs;
}

void write_observation(const Observation& observation, const fs::path& dir) {
  fs::create_directories(dir);
  for (const auto& [talker, image] : observation.roi_pictures) render::write_png(dir / ("mouth_roi_" + talker + ".png"), image);
  observation.features.write(dir);
}

}  // namespace vl::features
