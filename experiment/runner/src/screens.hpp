// The screens of a session, as drawing functions over the Window interface (private to
// vl_runner). Each draws one complete frame's content between begin_frame() and present().
// Layout is in window fractions so it holds at any resolution; text sizes scale with height.
#pragma once
#include <string>

#include "visemelab/media/decoded_clip.hpp"
#include "visemelab/runner/window.hpp"

namespace vl::runner::screens {

/// Where clips are drawn: centred, at most this fraction of the window.
inline constexpr ScreenPoint kClipCentre{0.5f, 0.5f};
inline constexpr float kClipMaxWidth = 0.56f;
inline constexpr float kClipMaxHeight = 0.70f;

struct Progress {
  int trial_index = 0;   ///< 1-based within the session
  int trials = 0;
  bool practice = false;
};

void instructions(Window& w, bool resumed, int first_trial, int trials);
void ready_cue(Window& w, const Progress& p);
/// The response screen: prompt, the typed text with a caret, and the refusal message if any.
void response_prompt(Window& w, const Progress& p, const std::string& typed, const std::string& message);
/// Drawn over every feedback frame: the written word on the left of the clip.
void feedback_word(Window& w, const std::string& word, const media::DecodedClip& clip);
void blank(Window& w);
/// In a group of stations: waiting for the others (or for the coordinator).
void waiting(Window& w, const std::string& message);
/// Escape pressed: asks for y/n over a dimmed hint of where the session is.
void confirm_end(Window& w, const Progress& p);
/// `already_answered`: a rerun that found every answer in the store and only ended the session.
void closing(Window& w, bool complete, int answered, int trials, bool already_answered = false);

}  // namespace vl::runner::screens
