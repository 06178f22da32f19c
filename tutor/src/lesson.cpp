// vl::tutor::Lesson and write_lesson_clip (lesson.hpp).
#include "visemelab/tutor/lesson.hpp"

#include <algorithm>
#include <cmath>

#include <map>
#include <unistd.h>

#include "caption.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/media/time_stretch.hpp"
#include "visemelab/media/video_writer.hpp"
#include "visemelab/render/clip_renderer.hpp"
#include "visemelab/synthesis/coarticulation.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl::tutor {

namespace {

constexpr int kCaptionBand_px = 84;  ///< below the views: up to three lines of the caption

/// The word's visemes' views, the preferred first, at most two, filled with the side cut and top.
std::vector<ViewChoice> lesson_views(const std::vector<const InternalViseme*>& visemes) {
  std::vector<TutorView> order;
  bool lips = false;
  for (int rank = 0; rank < 2; ++rank)
    for (const InternalViseme* v : visemes) {
      if (!v) continue;
      lips = lips || v->lips;
      if (rank < static_cast<int>(v->views.size())) order.push_back(v->views[static_cast<std::size_t>(rank)].view);
    }
  order.push_back(TutorView::SideCut);
  order.push_back(TutorView::Top);
  std::vector<ViewChoice> out;
  for (const TutorView view : order) {
    if (std::none_of(out.begin(), out.end(), [&](const ViewChoice& c) { return c.view == view; })) out.push_back({view, lips});
    if (out.size() == 2) break;
  }
  return out;
}

}  // namespace

void LessonOptions::validate() const {
  if (!(fps >= 1.0 && fps <= 120.0)) throw OptionError("fps", "must be 1..120, got " + std::to_string(fps));
  if (speed != 1.0 && speed != 0.5 && speed != 0.25 && speed != 0.125)
    throw OptionError("speed", "must be 1, 0.5, 0.25 or 0.125, got " + std::to_string(speed));
}

Lesson Lesson::of_word(const std::string& word, const ParameterSet& set, const InternalVisemes& visemes,
                       const LessonOptions& options) {
  options.validate();
  const Lexicon& lexicon = Lexicon::bundled();
  if (!lexicon.contains(Lexicon::normalise(word)))
    throw InputError(word, "not a word of the lexicon (wordlists/lexicon.tsv): a lesson is a monosyllabic lexicon word");
  Lesson l;
  l.word_ = Lexicon::normalise(word);
  l.options_ = options;
  l.speech_ = synthesize_word(l.word_, &lexicon);
  l.segments_ = to_segments(l.speech_);
  for (const Segment& s : l.segments_) l.segment_visemes_.push_back(visemes.of(s.phoneme));
  l.views_ = lesson_views(l.segment_visemes_);
  // Frame k shows utterance time k / fps x speed, up to and including the end.
  const double end_s = l.segments_.back().end_s;
  l.frame_count_ = static_cast<std::size_t>(std::floor(end_s / options.speed * options.fps + 1e-9)) + 1;
  std::vector<double> times;
  for (std::size_t k = 0; k < l.frame_count_; ++k) times.push_back(l.time_s(k));
  l.tracks_ = make_coarticulation_model(options.model)->evaluate(set, l.segments_, times);
  for (std::size_t i = 0; i < l.segments_.size(); ++i) {
    const double t = render::peak_time_s(set, l.segments_, i);
    const double k = std::round(std::clamp(t, 0.0, end_s) / options.speed * options.fps);
    l.peak_frames_.push_back(std::min(l.frame_count_ - 1, static_cast<std::size_t>(k)));
  }
  return l;
}

double Lesson::time_s(std::size_t k) const { return static_cast<double>(k) / options_.fps * options_.speed; }

std::span<const double> Lesson::values(std::size_t k) const {
  return std::span<const double>(tracks_.values).subspan(k * tracks_.columns(), tracks_.columns());
}

std::size_t Lesson::segment_at(std::size_t k) const {
  const double t = time_s(k);
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if (t < segments_[i].end_s) return i;
  return segments_.size() - 1;
}

const InternalViseme* Lesson::viseme_at(std::size_t k) const { return segment_visemes_[segment_at(k)]; }

std::string Lesson::caption(std::size_t k) const {
  const InternalViseme* v = viseme_at(k);
  if (!v) return word_;
  return word_ + ": /" + std::string(arpabet(segments_[segment_at(k)].phoneme)) + "/, " + v->name + ". " + v->child;
}

std::vector<std::int16_t> Lesson::played_samples() const {
  if (options_.speed == 1.0) return speech_.samples;
  return media::time_stretch(speech_.samples, {.factor = 1.0 / options_.speed, .sample_rate_hz = speech_.sample_rate_hz});
}

std::vector<float> played_pcm(const Lesson& lesson, const media::AudioFormat& format) {
  Speech played = lesson.speech();
  played.samples = lesson.played_samples();
  const std::filesystem::path wav =
      std::filesystem::temp_directory_path() / ("visemelab-lesson-" + std::to_string(::getpid()) + ".wav");
  write_wav(wav, played);
  std::vector<float> pcm;
  try {
    pcm = media::decode_audio(wav, format);
  } catch (...) {
    std::filesystem::remove(wav);
    throw;
  }
  std::filesystem::remove(wav);
  return pcm;
}

std::size_t write_lesson_clip(Scene& scene, const Lesson& lesson, const std::filesystem::path& path) {
  const int w = static_cast<int>(lesson.views().size()) * (scene.options().view_width_px + 8) - 8;
  const int h = scene.options().view_height_px + kCaptionBand_px;
  media::VideoSettings vs;
  vs.width_px = w;
  vs.height_px = h;
  vs.fps = lesson.options().fps;
  // Slowed, the speech time-stretched as the window plays it: the clip's sound then lasts as long
  // as its frames, each sound with the frames that show it.
  media::VideoWriter out(path, vs, lesson.played_samples(), lesson.speech().sample_rate_hz);
  render::Image frame(w, h);
  for (std::size_t k = 0; k < lesson.frames(); ++k) {
    const render::Image views = scene.draw_side_by_side(lesson.values(k), lesson.views());
    std::fill(frame.rgb.begin(), frame.rgb.end(), std::uint8_t{0});
    std::copy(views.rgb.begin(), views.rgb.end(), frame.rgb.begin());
    draw_caption(frame, lesson.caption(k), 17.0);
    out.add_frame(frame.view());
  }
  out.finish();
  return lesson.frames();
}

std::vector<std::filesystem::path> export_lessons(Scene& scene, const std::vector<Lesson>& lessons,
                                                  const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path index = dir / "lessons.csv";
  const std::vector<std::string> header = {"word", "clip", "frames", "fps", "speed", "duration_s", "views", "sha256"};
  std::map<std::string, std::vector<std::string>> rows;  // by clip file name
  if (std::filesystem::exists(index)) {
    const CsvTable old = read_csv(index);
    old.require_columns(header);
    for (const CsvRow& row : old.rows) {
      std::vector<std::string> fields;
      for (const std::string& h : header) fields.push_back(old.text(row, h));
      rows[old.text(row, "clip")] = fields;
    }
  }
  std::vector<std::filesystem::path> written;
  for (const Lesson& l : lessons) {
    const double speed = l.options().speed;
    const std::string file = l.word() + (speed == 1.0 ? "" : "-slow" + std::to_string(static_cast<int>(std::lround(1 / speed)))) + ".mp4";
    const std::size_t frames = write_lesson_clip(scene, l, dir / file);
    std::string views;
    for (const ViewChoice& v : l.views()) views += (views.empty() ? "" : " ") + view_name(v.view);
    rows[file] = {l.word(), file, std::to_string(frames), format_number(l.options().fps), format_number(speed),
                  format_number(l.segments().back().end_s / speed), views, sha256_file(dir / file)};
    written.push_back(dir / file);
  }
  std::vector<std::vector<std::string>> table;
  for (const auto& [file, fields] : rows) table.push_back(fields);
  write_csv(index, header, table);
  return written;
}

}  // namespace vl::tutor
