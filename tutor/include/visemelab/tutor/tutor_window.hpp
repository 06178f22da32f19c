// `visemelab tutor`'s window (seed section 9, Table 3): a speech therapist and a child look
// inside the mouth. A GLFW window with Dear ImGui controls, drawing with tutor::Scene in the
// window's own OpenGL context:
//   - show a word (any lexicon word: played at speed 1 with its espeak-ng speech, or slowed to
//     1/2, 1/4, 1/8 with the speech time-stretched to match at its pitch, media/time_stretch.hpp;
//     stepped frame by frame; optionally pausing at each segment's peak),
//     a sound at its targets (any phoneme; an internal viseme's phases), or a pair of internal
//     visemes side by side in the view that shows the difference (Table 3: /s/ against /sh/);
//   - the chosen views side by side; the current segment's internal viseme and its instructions
//     for the child and the therapist; an EPG panel (the layout's electrodes, filled where the
//     tongue touches).
// Keys (when no text field has the focus): Space play/pause, Left/Right step a frame, 1 2 4 8
// the speed (1, 1/2, 1/4, 1/8), P pause at peaks, Escape quit.
//
// With `events`, JSON lines on stdout say what the window does ("tutor_ready", "shown",
// "playback_start", "playback_end", "peak"), so that tests under Xvfb know when to look.
//
//   vl::tutor::TutorWindowOptions o;
//   o.word = "sash";
//   return vl::tutor::run_tutor_window(set, o);
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "visemelab/common/phoneme.hpp"
#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/tutor/scene.hpp"

namespace vl::tutor {

struct TutorWindowOptions {
  int width_px = 1440;
  int height_px = 820;
  int view_width_px = 480;   ///< each view's picture
  int view_height_px = 360;
  /// What to show first (at most one of them; none: the first internal viseme).
  std::string word;
  std::optional<Phoneme> phoneme;
  std::string viseme;                       ///< an internal viseme's name
  std::vector<std::string> compare;         ///< two internal visemes' names
  std::vector<ViewChoice> views;            ///< empty: the views the shown sound or word asks for
  double speed = 1.0;                       ///< 1, 0.5, 0.25 or 0.125
  bool play = false;                        ///< start playing the word at once
  bool pause_at_peaks = false;
  std::string audio_device;                 ///< PortAudio output ("" the default)
  bool audio = true;                        ///< false: no sound, no device opened
  bool events = false;                      ///< JSON lines on stdout
  std::shared_ptr<const head::HeadShape> head_shape;  ///< a reshaped talker (null: the canonical head)
  /// Throws vl::OptionError naming the field.
  void validate() const;
};

/// Opens the window and runs until it is closed (or Escape). Returns 0. Throws InputError for a
/// word outside the lexicon or an unknown viseme before the window opens.
int run_tutor_window(const ParameterSet& set, const TutorWindowOptions& options);

}  // namespace vl::tutor
