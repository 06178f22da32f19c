// `visemelab workbench`'s window (seed section 9, Figure 5: the development system): a modeller
// edits a parameter set with sliders and sees the head change. A GLFW window with Dear ImGui:
//   - the set's parameters as sliders grouped jaw, lips, tongue, velum (and any other), editing
//     the chosen phoneme's targets; a second panel with the chosen parameter's dominance fields
//     (alpha, the two rates, c, the peak's offset) and the dominance function they make;
//   - the head at the phoneme's targets in the views inside the mouth (tutor::Scene: the side cut,
//     the transparent front and side, the top view with the EPG electrodes), redrawn on each edit;
//   - a word played with the set as edited (espeak-ng speech, PortAudio), frame by frame in the
//     same views;
//   - undo and redo of every step (a slider's drag is one), save and save-as: the loaded file
//     with only the edited fields changed (edit_session.hpp);
//   - natural tongue data (contours, surfaces, EPG; natural_data.hpp) drawn over the head at the
//     phoneme (points in cyan; the EPG's pattern ringed on the palatogram) and fitted from the
//     panel on a worker thread, the fit's targets arriving as one undoable step.
// Keys (when no text field has the keyboard): Ctrl+S save, Ctrl+Z undo, Ctrl+Y redo, Space
// play the word, F fit the phoneme to the data, O the data over the head on or off, Escape quit (refused while edits are unsaved:
// press it twice).
//
// With `events`, JSON lines on stdout say what the window does ("workbench_ready" with where each
// slider is, "edited", "saved", "undone", "fit_done", "playback_end"...), for tests under Xvfb.
//
//   vl::workbench::WorkbenchOptions o;
//   o.output = "mine.json";
//   return vl::workbench::run_workbench_window(vl::ParameterSet::bundled_path("baseline"), o);
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "visemelab/common/phoneme.hpp"

namespace vl::head {
struct HeadShape;
}

namespace vl::workbench {

class NaturalData;

struct WorkbenchOptions {
  int width_px = 1480;
  int height_px = 940;
  int view_width_px = 480;  ///< each of the four views
  int view_height_px = 320;
  std::optional<Phoneme> phoneme;  ///< edited first (default /t/)
  std::string word = "tea";        ///< played with Space
  /// Where Save writes (empty: the loaded file; a bundled set is never written over: Save asks for
  /// a path then).
  std::filesystem::path output;
  std::shared_ptr<const NaturalData> data;  ///< shown and fitted; null: none
  std::string epg_layout = "reading62";     ///< the top view's and the palatogram's electrodes
  std::string audio_device;                 ///< PortAudio output ("" the default)
  bool audio = true;
  bool events = false;
  /// Throws vl::OptionError naming the field.
  void validate() const;
};

/// Opens `parameter_set` (InputError naming the file and field), then the window, and runs until
/// it is closed. Returns 0.
int run_workbench_window(const std::filesystem::path& parameter_set, const WorkbenchOptions& options);

}  // namespace vl::workbench
