#include "screens.hpp"

#include <algorithm>

namespace vl::runner::screens {
namespace {

std::string progress_label(const Progress& p) {
  std::string s = p.practice ? "Practice  \xC2\xB7  " : "";
  return s + "Trial " + std::to_string(p.trial_index) + " of " + std::to_string(p.trials);
}

void corner_label(Window& w, const Progress& p) {
  w.draw_text(progress_label(p), TextSize::small, {0.04f, 0.06f}, Align::left, TextTone::dim);
}

}  // namespace

void instructions(Window& w, bool resumed, int first_trial, int trials) {
  w.draw_text("Speechreading", TextSize::large, {0.5f, 0.2f});
  w.draw_text("In each trial a face says one word without sound.", TextSize::medium, {0.5f, 0.36f});
  w.draw_text("Type the word you think it said and press Enter.", TextSize::medium, {0.5f, 0.45f});
  w.draw_text("You will then see it again, with sound and the word written.", TextSize::medium, {0.5f, 0.54f});
  if (resumed) {
    w.draw_text("Continuing at trial " + std::to_string(first_trial) + " of " + std::to_string(trials) + ".",
                TextSize::medium, {0.5f, 0.66f}, Align::centre, TextTone::warning);
  }
  w.draw_text("Press any key to start.", TextSize::large, {0.5f, 0.8f});
}

void ready_cue(Window& w, const Progress& p) {
  corner_label(w, p);
  w.draw_text("+", TextSize::huge, {0.5f, 0.5f});
  w.draw_text("Watch the face", TextSize::medium, {0.5f, 0.72f}, Align::centre, TextTone::dim);
}

void response_prompt(Window& w, const Progress& p, const std::string& typed, const std::string& message) {
  corner_label(w, p);
  w.draw_text("Which word was it?", TextSize::large, {0.5f, 0.28f});
  // The typed text is centred as a whole; the caret follows it.
  const float width = w.text_width(typed, TextSize::huge);
  w.draw_text(typed, TextSize::huge, {0.5f - width / 2.0f, 0.5f}, Align::left);
  w.draw_text("_", TextSize::huge, {0.5f + width / 2.0f + 0.005f, 0.5f}, Align::left, TextTone::dim);
  if (!message.empty()) w.draw_text(message, TextSize::medium, {0.5f, 0.68f}, Align::centre, TextTone::warning);
  w.draw_text("Type the word, then press Enter.   Backspace corrects.", TextSize::small, {0.5f, 0.9f},
              Align::centre, TextTone::dim);
}

void feedback_word(Window& w, const std::string& word, const media::DecodedClip& clip) {
  // Mirror the clip's fitted width (Window::draw_video_frame) to find the left margin's centre.
  const float scale = std::min(kClipMaxWidth * w.width_px() / clip.width, kClipMaxHeight * w.height_px() / clip.height);
  const float clip_w = clip.width * scale / w.width_px();
  const float margin_centre = (kClipCentre.x - clip_w / 2.0f) / 2.0f;
  const bool fits = w.text_width(word, TextSize::huge) < 2.0f * margin_centre * 0.92f;
  w.draw_text(word, fits ? TextSize::huge : TextSize::large, {margin_centre, 0.5f});
}

void blank(Window&) {}

void waiting(Window& w, const std::string& message) {
  w.draw_text(message, TextSize::medium, {0.5f, 0.5f}, Align::centre, TextTone::dim);
}

void confirm_end(Window& w, const Progress& p) {
  corner_label(w, p);
  w.draw_text("End the session now?", TextSize::large, {0.5f, 0.4f});
  w.draw_text("Y = end (you can continue later)      N = go on", TextSize::medium, {0.5f, 0.56f});
}

void closing(Window& w, bool complete, int answered, int trials, bool already_answered) {
  if (complete) {
    w.draw_text("The session is complete.", TextSize::large, {0.5f, 0.4f});
    w.draw_text("Thank you!", TextSize::large, {0.5f, 0.52f});
    if (already_answered)
      w.draw_text("All " + std::to_string(answered) + " answers had already been recorded.", TextSize::medium,
                  {0.5f, 0.66f}, Align::centre, TextTone::dim);
  } else {
    w.draw_text("The session has been paused.", TextSize::large, {0.5f, 0.4f});
    w.draw_text(std::to_string(answered) + " of " + std::to_string(trials) + " trials done; it will continue from here.",
                TextSize::medium, {0.5f, 0.52f});
  }
  w.draw_text("Press any key to close.", TextSize::small, {0.5f, 0.85f}, Align::centre, TextTone::dim);
}

}  // namespace vl::runner::screens
