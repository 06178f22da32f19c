// A lesson: one word prepared for the speech tutor (seed section 9). Its espeak-ng speech and
// segments, the coarticulated parameter values at every frame (played at a speed: 1, 1/2, 1/4 or
// 1/8; a slowed lesson shows the same movement over more frames), the views that show its sounds
// best, and per frame the segment being spoken, its internal viseme and what to point out. CV and
// CVC words ("sash", "Seth") carry each segment's instruction in turn.
//
//   vl::tutor::Lesson lesson = vl::tutor::Lesson::of_word("sash", set, visemes, {});
//   for (std::size_t k = 0; k < lesson.frames(); ++k) {
//     std::span<const double> v = lesson.values(k);     // draw with Scene
//     std::string caption = lesson.caption(k);          // "/s/ alveolar fricative: Point the tip ..."
//   }
//   vl::tutor::write_lesson_clip(scene, lesson, "lessons/sash.mp4");   // H.264 + AAC, captioned
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "visemelab/speech/speech.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/synthesis/tracks.hpp"
#include "visemelab/tutor/scene.hpp"

namespace vl::media {
struct AudioFormat;
}

namespace vl::tutor {

struct LessonOptions {
  double fps = 30.0;
  /// Playback speed: 1, 0.5, 0.25 or 0.125; a lesson at speed s lasts the word's duration / s,
  /// and its speech is played (and put in its clip) time-stretched by 1 / s at its pitch.
  double speed = 1.0;
  std::string model = "cohen-massaro";
  /// Throws vl::OptionError naming the field.
  void validate() const;
};

class Lesson {
 public:
  /// Synthesises `word` with espeak-ng (an InputError for a word that is not in the bundled
  /// lexicon) and evaluates the set's coarticulation at every frame.
  static Lesson of_word(const std::string& word, const ParameterSet& set, const InternalVisemes& visemes,
                        const LessonOptions& options);

  const std::string& word() const { return word_; }
  const Segments& segments() const { return segments_; }
  const Speech& speech() const { return speech_; }
  /// The speech as the lesson plays it: slowed, time-stretched by 1 / speed at its pitch
  /// (media::time_stretch), so that it lasts as long as the frames and each sound is heard while
  /// its frames are shown (frame k shows utterance time k / fps x speed, the stretched speech
  /// sounds it at k / fps).
  std::vector<std::int16_t> played_samples() const;
  const LessonOptions& options() const { return options_; }
  /// The views that show this word's sounds: its internal visemes' views in order (the
  /// preferred first), at most two, filled up with the side cut and the top view; the lips
  /// drawn when any of its visemes asks for them.
  const std::vector<ViewChoice>& views() const { return views_; }

  std::size_t frames() const { return frame_count_; }
  /// The utterance time frame k shows: k / fps x speed.
  double time_s(std::size_t k) const;
  std::span<const double> values(std::size_t k) const;
  /// The segment frame k falls in (index into segments()).
  std::size_t segment_at(std::size_t k) const;
  /// The frame nearest each segment's Cohen-Massaro peak, for pausing there (one per segment).
  const std::vector<std::size_t>& peak_frames() const { return peak_frames_; }
  /// The internal viseme of frame k's segment, or nullptr (a vowel, /p b m f v hh/, silence).
  const InternalViseme* viseme_at(std::size_t k) const;
  /// "sash: /s/, alveolar fricative. <the child's instruction>", or the word alone.
  std::string caption(std::size_t k) const;

 private:
  std::string word_;
  Segments segments_;
  Speech speech_;
  LessonOptions options_;
  std::vector<ViewChoice> views_;
  Tracks tracks_;
  std::size_t frame_count_ = 0;
  std::vector<std::size_t> peak_frames_;
  std::vector<const InternalViseme*> segment_visemes_;
};

/// The lesson as a clip a teacher can share: its views side by side over a caption band (the
/// current segment's instruction), H.264 + AAC (the speech; slowed, time-stretched to match by
/// media::time_stretch), at
/// the lesson's fps, written through a temporary (complete or absent). Returns the frames written.
std::size_t write_lesson_clip(Scene& scene, const Lesson& lesson, const std::filesystem::path& path);

/// `visemelab tutor --export`: each lesson's clip in `dir` (DIR/<word>.mp4 at speed 1,
/// DIR/<word>-slow2.mp4, -slow4, -slow8 slowed), then DIR/lessons.csv, the index of every clip
/// in the folder (word, clip, frames, fps, speed, duration_s, views, sha256): rows of clips made
/// earlier and not made again are kept, so a folder can hold several speeds. Returns the clips.
std::vector<std::filesystem::path> export_lessons(Scene& scene, const std::vector<Lesson>& lessons,
                                                  const std::filesystem::path& dir);

/// played_samples() resampled by FFmpeg to an audio device's format (interleaved float PCM), as
/// the tutor's and the workbench's windows give it to the runner's PortAudio output.
std::vector<float> played_pcm(const Lesson& lesson, const media::AudioFormat& format);

}  // namespace vl::tutor
