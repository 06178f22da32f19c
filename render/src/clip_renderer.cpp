#include "visemelab/render/clip_renderer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "frame_queue.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/phoneme.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/common/worker_pool.hpp"
#include "visemelab/render/clip_metadata.hpp"
#include "visemelab/synthesis/head_parameters.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"
#include "visemelab/render/inside_view.hpp"
#include "visemelab/synthesis/coarticulation.hpp"

namespace vl::render {
namespace {

constexpr int kSilenceRate_hz = 22050;
constexpr std::size_t kQueueFrames = 6;  // ~3.5 MB at 640x480 per queue


std::string frame_name(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "%05zu.png", k);
  return name;
}

}  // namespace

struct ClipRenderer::Impl {
  ClipSettings settings;
  ParameterSet set;
  OffscreenContext context;  // before every GL object below
  head::Head head;
  head::HeadMesh mesh;
  HeadRenderer renderer;
  FrameTarget target;
  Camera camera;
  std::unique_ptr<CoarticulationModel> model;
  std::optional<InsideDrawing> inside;  ///< set for the views inside the mouth

  Impl(const ParameterSet& s, const ClipSettings& cs)
      : settings(cs),
        set(s),
        head(set, cs.head),
        mesh(head.neutral()),
        renderer(mesh),
        target(cs.width_px, cs.height_px, cs.msaa_samples),
        camera(make_camera(cs.view, landmarks_of(head), double(cs.width_px) / cs.height_px)),
        model(make_coarticulation_model(cs.model)) {
    renderer.set_mouth_centre(head.mouth_centre_mm());
    if (const std::optional<InsideView> v = inside_view_of(cs.view))
      inside.emplace(head, InsideViewOptions{*v, cs.lips}, cs.electrodes_mm);
  }

  void draw_into(std::span<const double> values, Image& out) {
    head.deform(values, mesh);
    renderer.update(mesh);
    target.bind();
    if (inside) renderer.draw(camera, target.width_px(), target.height_px(), inside->prepare(renderer, mesh));
    else renderer.draw(camera, target.width_px(), target.height_px());
    target.read(out);
  }
};

ClipRenderer::ClipRenderer(const ParameterSet& set, const ClipSettings& settings)
    : impl_(std::make_unique<Impl>(set, settings)) {}
ClipRenderer::~ClipRenderer() = default;

const ClipSettings& ClipRenderer::settings() const { return impl_->settings; }
const ParameterSet& ClipRenderer::parameter_set() const { return impl_->set; }
const head::Head& ClipRenderer::head() const { return impl_->head; }
std::string ClipRenderer::renderer_description() const { return impl_->context.description(); }

std::vector<double> ClipRenderer::neutral_values() const {
  std::vector<double> values;
  for (const ParameterSpec& p : impl_->set.parameters()) values.push_back(p.neutral);
  return values;
}

Tracks ClipRenderer::tracks(const Segments& segments, std::optional<std::size_t> frames) const {
  std::vector<double> times;
  if (frames) {
    for (std::size_t k = 0; k < *frames; ++k) times.push_back(static_cast<double>(k) / impl_->settings.fps);
  } else {
    times = frame_times(segments.back().end_s, impl_->settings.fps);
  }
  return impl_->model->evaluate(impl_->set, segments, times);
}

Image ClipRenderer::draw(std::span<const double> values) {
  Image out;
  impl_->draw_into(values, out);
  return out;
}

Image ClipRenderer::draw_at(const Segments& segments, double t_s) {
  const double times[1] = {t_s};
  const Tracks t = impl_->model->evaluate(impl_->set, segments, times);
  return draw(t.values);
}

namespace {

// The steps of ClipRenderer::render, in order. Only encode_frames and publish_clip write, and
// both write to temporaries first: the video to VideoWriter's temporary (renamed by finish()),
// the frames to a hidden folder; clip.json, the mark of a complete clip, is written last.

/// The request's source name for messages; throws InputError for segments or audio that cannot
/// make a clip. Writes nothing.
std::string check_request(const ClipRequest& request) {
  const std::string source = request.word.empty() ? std::string("segments") : request.word;
  validate_segments(request.segments, source);
  if (std::abs(request.segments.front().start_s) > 1e-6) {
    throw InputError(source, "segments must start at 0 s (the first audio sample)");
  }
  if (request.speech.samples.empty() || request.speech.sample_rate_hz <= 0) {
    throw InputError(source, "no audio to go with the segments");
  }
  if (request.frames && *request.frames == 0) throw InputError(source, "a clip needs at least one frame");
  return source;
}

/// Removes a folder on scope exit unless it has been renamed away (the hidden frames folder).
struct RemoveOnExit {
  std::filesystem::path path;
  ~RemoveOnExit() {
    std::error_code ignored;
    if (!path.empty()) std::filesystem::remove_all(path, ignored);
  }
};

/// Draws every frame of `tracks` and hands it to the video encoder (folder/clip.mp4, committed
/// when complete) and the PNG writer (into `frames_temp`), three stages of vl::run_stages joined
/// by bounded queues; the drawing stays on the calling thread, where the GL context is current.
/// A failing stage closes both queues, which stops the others at their next push or pop; the
/// first error is rethrown after all have stopped, and the video is then never finished.
void encode_frames(ClipRenderer::Impl& m, const Tracks& tracks, const Speech& speech,
                   const std::filesystem::path& folder, const std::filesystem::path& frames_temp) {
  using Frame = std::shared_ptr<const Image>;
  FrameQueue<Frame> to_encoder(kQueueFrames), to_png(kQueueFrames);
  std::unique_ptr<media::VideoWriter> video;
  if (m.settings.write_video) {
    media::VideoSettings vs;
    vs.width_px = m.settings.width_px;
    vs.height_px = m.settings.height_px;
    vs.fps = m.settings.fps;
    vs.x264_preset = m.settings.x264_preset;
    vs.crf = m.settings.crf;
    video = std::make_unique<media::VideoWriter>(folder / "clip.mp4", vs, speech.samples, speech.sample_rate_hz);
  }
  auto stop_all = [&] {
    to_encoder.close();
    to_png.close();
  };
  auto draw = [&] {
    for (std::size_t k = 0; k < tracks.frames(); ++k) {
      auto image = std::make_shared<Image>();
      m.draw_into(std::span<const double>(tracks.values).subspan(k * tracks.columns(), tracks.columns()), *image);
      const Frame frame = std::move(image);
      if (m.settings.write_video && !to_encoder.push(frame)) break;  // closed: another stage failed
      if (m.settings.write_frames && !to_png.push(frame)) break;
    }
    stop_all();  // closing a queue lets its consumer drain what is queued and stop
  };
  auto encode = [&] {
    while (auto frame = to_encoder.pop()) {
      if (video) video->add_frame((*frame)->view());
    }
  };
  auto write_pngs = [&] {
    std::size_t k = 0;
    while (auto frame = to_png.pop()) write_png_in_place(frames_temp / frame_name(k++), **frame);
  };
  run_stages({draw, encode, write_pngs}, stop_all);
  if (video) video->finish();  // every stage succeeded: commit clip.mp4
}

/// clip.json's content for a clip whose media files are in `folder` (their hashes are read).
ClipMetadata describe_clip(const ClipRenderer::Impl& m, const ClipRequest& request, std::size_t frames,
                           const std::filesystem::path& folder) {
  ClipMetadata meta;
  meta.word = request.word;
  meta.segments = request.segments;
  meta.parameter_set = m.set.name();
  meta.parameter_set_path = m.set.source_path().string();
  meta.parameter_set_sha256 = m.set.sha256();
  meta.coarticulation_model = m.model->name();
  meta.fps = m.settings.fps;
  meta.frames = frames;
  meta.duration_s = request.segments.back().end_s;
  meta.width_px = m.settings.width_px;
  meta.height_px = m.settings.height_px;
  meta.view = view_name(m.settings.view);
  if (m.inside) {
    meta.lips = m.settings.lips;
    if (m.inside->options().view == InsideView::Top) meta.electrodes = m.settings.electrodes_mm.size();
  }
  const auto& specs = m.set.parameters();
  if (std::any_of(specs.begin(), specs.end(), [](const ParameterSpec& p) { return match_head_parameter(p.name).side != Side::Both; }))
    meta.midline_blend_mm = m.settings.head.midline_blend_mm;
  if (m.settings.head.shape) meta.head_sha256 = m.settings.head.shape->sha256;
  meta.audio_source = request.audio_source;
  meta.audio_sample_rate_hz = request.speech.sample_rate_hz;
  meta.speech_sha256 = sha256_file(folder / "speech.wav");
  if (m.settings.write_video) meta.clip_sha256 = sha256_file(folder / "clip.mp4");
  meta.video_codec = "libx264 " + m.settings.x264_preset + " crf " + std::to_string(m.settings.crf) +
                     " yuv420p, no B-frames";
  meta.audio_codec = "aac 64 kbit/s";
  meta.frames_written = m.settings.write_frames;
  meta.renderer = m.context.description();
  meta.software_version = software_version();
  meta.timing = request.timing;
  return meta;
}

}  // namespace

ClipResult ClipRenderer::render(const ClipRequest& request, const std::filesystem::path& folder) {
  const Stopwatch watch;
  Impl& m = *impl_;
  check_request(request);
  const Tracks tracks = this->tracks(request.segments, request.frames);  // everything the frames show, computed first

  std::filesystem::create_directories(folder);
  // A stale clip.json would vouch for files about to be replaced: remove it first.
  std::filesystem::remove(folder / "clip.json");
  const std::filesystem::path frames_temp = folder / (".frames.partial-" + std::to_string(::getpid()));
  std::filesystem::remove_all(frames_temp);
  if (m.settings.write_frames) std::filesystem::create_directories(frames_temp);
  const RemoveOnExit cleanup{frames_temp};
  encode_frames(m, tracks, request.speech, folder, frames_temp);

  // Publish: the frames folder, the audio and tracks, and clip.json last.
  if (m.settings.write_frames) {
    std::filesystem::remove_all(folder / "frames");
    std::filesystem::rename(frames_temp, folder / "frames");
  }
  write_wav(folder / "speech.wav", request.speech);
  write_tracks_csv(folder / "tracks.csv", tracks);
  write_file_atomically(folder / "clip.json", to_json(describe_clip(m, request, tracks.frames(), folder)).dump(2) + "\n");

  ClipResult result;
  result.frames = tracks.frames();
  result.duration_s = request.segments.back().end_s;
  result.folder = folder;
  result.render_wall_s = watch.elapsed_s();
  return result;
}

double peak_time_s(const ParameterSet& set, const Segments& segments, std::size_t index) {
  const Segment& s = segments.at(index);
  std::vector<double> offsets;
  for (std::size_t k = 0; k < set.parameter_count(); ++k) {
    if (set.is_listed(s.phoneme, k)) offsets.push_back(set.definition(s.phoneme, k).peak_offset_s);
  }
  double offset = 0.0;
  if (!offsets.empty()) {
    std::nth_element(offsets.begin(), offsets.begin() + offsets.size() / 2, offsets.end());
    offset = offsets[offsets.size() / 2];
  }
  return std::clamp(s.centre_s() + offset, segments.front().start_s, segments.back().end_s);
}

std::vector<Still> resolve_stills(const ParameterSet& set, const Segments& segments,
                                  const std::vector<std::string>& names, const std::string& word) {
  std::vector<Still> stills;
  for (const std::string& name : names) {
    if (name == "neutral") {
      stills.push_back({name, std::nullopt});
      continue;
    }
    const auto phoneme = phoneme_from_arpabet(name);
    if (!phoneme) throw OptionError("stills", "'" + name + "' is not an ARPAbet phoneme or 'neutral'");
    const auto first = std::find_if(segments.begin(), segments.end(), [&](const Segment& s) { return s.phoneme == *phoneme; });
    if (first == segments.end()) throw OptionError("stills", "phoneme '" + name + "' does not occur in '" + word + "'");
    stills.push_back({std::string(arpabet(*phoneme)),
                      peak_time_s(set, segments, static_cast<std::size_t>(first - segments.begin()))});
  }
  return stills;
}

std::filesystem::path write_still(ClipRenderer& renderer, const Segments& segments, const Still& still,
                                  const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / ("still-" + still.name + ".png");
  const Image img = still.time_s ? renderer.draw_at(segments, *still.time_s) : renderer.draw(renderer.neutral_values());
  write_png(path, img, 6);  // a still is kept, not streamed: spend the time on a smaller file
  return path;
}

Speech silent_speech(const std::string& word, const Segments& segments) {
  Speech speech;
  speech.text = word;
  speech.sample_rate_hz = kSilenceRate_hz;
  const auto n = static_cast<std::size_t>(std::lround(segments.back().end_s * kSilenceRate_hz));
  speech.samples.assign(std::max<std::size_t>(n, 1), 0);
  for (const Segment& s : segments) {
    if (s.phoneme != Phoneme::SIL) speech.phonemes.push_back(TimedPhoneme{s.phoneme, s.start_s, s.end_s});
  }
  return speech;
}

}  // namespace vl::render
