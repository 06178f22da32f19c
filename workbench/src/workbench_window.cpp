// vl::workbench::run_workbench_window (workbench_window.hpp): the sliders edit an EditSession, the
// head is drawn by tutor::Scene in the window's own OpenGL context and shown as one texture, a word
// is played as the tutor plays it (tutor::Lesson and Playback, the runner's PortAudio output), and
// fits run on a worker thread.
#include "visemelab/workbench/workbench_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <future>

#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/epg/layout.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/runner/audio_output.hpp"
#include "visemelab/runner/event_log.hpp"
#include "visemelab/synthesis/dominance.hpp"
#include "visemelab/tutor/imgui_shell.hpp"
#include "visemelab/tutor/internal_visemes.hpp"
#include "visemelab/tutor/lesson.hpp"
#include "visemelab/tutor/playback.hpp"
#include "visemelab/tutor/scene.hpp"
#include "visemelab/workbench/edit_session.hpp"
#include "visemelab/workbench/natural_data.hpp"

namespace vl::workbench {

namespace {

using tutor::TutorView;
using tutor::ViewChoice;

/// The slider groups of Figure 5, by parameter name; a parameter in none is shown under "other".
struct Group {
  const char* name;
  bool (*holds)(const std::string&);
};
bool starts(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }
const std::array<Group, 4> kGroups = {{
    {"jaw", [](const std::string& n) { return starts(n, "jaw_"); }},
    {"lips", [](const std::string& n) {
       return starts(n, "lip_") || starts(n, "upper_lip") || starts(n, "lower_lip") || starts(n, "mouth_width") || starts(n, "cheek_hollow") ||
              starts(n, "philtrum_indent");  // with the per-side forms (_left, _right)
     }},
    {"tongue", [](const std::string& n) { return starts(n, "tongue_"); }},
    {"velum", [](const std::string& n) { return starts(n, "velum_"); }},
}};

const std::array<ViewChoice, 4> kViews = {{{TutorView::SideCut, true}, {TutorView::Front, true}, {TutorView::Top, false}, {TutorView::Side, true}}};
constexpr int kPanel_px = 480;    ///< the sliders' column
constexpr float kSlider_px = 250;  ///< each slider's frame

/// The Cohen-Massaro dominance of a segment whose centre is at 0 s, at `t_s` (the engine's own
/// formula, synthesis/dominance.hpp: the peak at peak_offset_s).
double dominance(const Definition& d, double t_s) {
  return std::exp(log_dominance(d.alpha, d.theta_anticipatory, d.theta_carryover, d.c, d.peak_offset_s, t_s));
}

std::string unit_format(const ParameterSpec& spec) { return "%.2f " + spec.unit; }

class WorkbenchApp {
 public:
  WorkbenchApp(EditSession session, const WorkbenchOptions& o)
      : options_(o),
        session_(std::move(session)),
        visemes_(tutor::InternalVisemes::load(tutor::InternalVisemes::bundled_path())),
        events_(runner::EventLog::for_sink(o.events ? "-" : "")),
        phoneme_(o.phoneme.value_or(Phoneme::T)) {
    save_path_ = options_.output.empty() ? default_save_path() : options_.output.string();
    word_.fill('\0');
    std::copy_n(o.word.begin(), std::min<std::size_t>(o.word.size(), word_.size() - 1), word_.begin());
    path_text_.fill('\0');
    std::copy_n(save_path_.begin(), std::min<std::size_t>(save_path_.size(), path_text_.size() - 1), path_text_.begin());
  }

  int run() {
    render::WindowContext window(options_.width_px, options_.height_px, "visemelab workbench");
    tutor::SceneOptions so;
    so.view_width_px = options_.view_width_px;
    so.view_height_px = options_.view_height_px;
    so.epg_layout = options_.epg_layout;
    scene_ = std::make_unique<tutor::Scene>(session_.set(), so);
    grid_ = scene_->electrode_grid();
    if (options_.audio) audio_ = runner::AudioOutput::open(options_.audio_device);
    tutor::ImGuiShell ui(window.window());
    picture_.emplace();
    int fb_w = 0, fb_h = 0;
    window.framebuffer_size(fb_w, fb_h);
    bool announced = false;
    while (!window.should_close() && !quit_) {
      wait_for_events();
      keys(ui.take_keys());
      collect_fit();
      advance_playback();
      if (dirty_) redraw();
      window.bind_default_framebuffer();
      ui.new_frame();
      sliders_window(fb_h);
      views_window(fb_w);
      dominance_window(fb_h);
      data_window(fb_w, fb_h);
      window.framebuffer_size(fb_w, fb_h);
      ui.render(fb_w, fb_h);
      window.swap_buffers();
      if (!announced || layout_changed_) {
        // After the first frame is on the screen: where each slider is, so that a test can move one.
        events_->print_only(announced ? "layout" : "workbench_ready",
                            {{"window", {fb_w, fb_h}}, {"file", session_.path().string()}, {"phoneme", arpabet(phoneme_)},
                             {"save_path", save_path_}, {"sliders", slider_rects_}});
        announced = true;
        layout_changed_ = false;
      }
      if (shown_pending_) {
        events_->print_only("shown", shown_);
        shown_pending_ = false;
      }
    }
    if (fit_.valid()) {
      stop_fit_ = true;
      fit_.wait();
    }
    if (audio_) audio_->stop();
    picture_.reset();
    scene_.reset();
    return 0;
  }

 private:
  // --- editing -------------------------------------------------------------------------------

  std::string default_save_path() const {
    // A bundled set is never written over: the edit goes beside the working folder's files.
    const std::filesystem::path p = session_.path();
    const bool bundled = std::filesystem::weakly_canonical(p).parent_path() ==
                         std::filesystem::weakly_canonical(ParameterSet::bundled_path("baseline")).parent_path();
    return bundled ? (std::filesystem::current_path() / (p.stem().string() + "-edited.json")).string() : p.string();
  }

  void edit(std::size_t k, Field f, double value, bool continuing) {
    const double before = field_value(session_.set().definition(phoneme_, k), f);
    try {
      session_.set_value(phoneme_, k, f, value, continuing);
    } catch (const OptionError& e) {
      status_ = e.what();
      return;
    }
    const double after = field_value(session_.set().definition(phoneme_, k), f);
    if (after == before) return;
    events_->print_only("edited", {{"phoneme", arpabet(phoneme_)}, {"parameter", session_.set().parameters()[k].name},
                                   {"field", field_key(f)}, {"before", before}, {"after", after}, {"steps", session_.steps()}});
    after_change();
  }

  void after_change() {
    lesson_.reset();  // the word is spoken again with the set as it is now
    playback_.reset();
    dirty_ = true;
  }

  void save() {
    const std::string path(path_text_.data());
    if (path.empty()) {
      status_ = "save: give a file name";
      return;
    }
    try {
      const std::size_t changes = session_.changes().size();
      session_.save(path);
      save_path_ = path;
      status_ = "saved " + path + " (" + std::to_string(changes) + " fields changed)";
      events_->print_only("saved", {{"path", path}, {"changes", changes}});
      quit_asked_ = false;
    } catch (const std::exception& e) {  // InputError (validation) or a file system error
      status_ = std::string("not saved: ") + e.what();
      events_->print_only("save_refused", {{"path", path}, {"message", e.what()}});
    }
  }

  void undo(bool redo) {
    const std::string label = redo ? "" : session_.undo_label();
    if (!(redo ? session_.redo() : session_.undo())) return;
    events_->print_only(redo ? "redone" : "undone", {{"step", label}, {"steps", session_.steps()}});
    after_change();
  }

  // --- fitting -------------------------------------------------------------------------------

  void start_fit(bool all) {
    if (!options_.data || fit_.valid()) return;
    NaturalFitOptions o;
    if (!all) {
      if (!options_.data->observation(phoneme_) && !options_.data->epg_target(phoneme_)) {
        status_ = "the data have no /" + std::string(arpabet(phoneme_)) + "/";
        return;
      }
      o.phonemes = {phoneme_};
    }
    o.stop = &stop_fit_;
    stop_fit_ = false;
    events_->print_only("fit_started", {{"data", options_.data->describe()}, {"phonemes", all ? "all" : arpabet(phoneme_)}});
    // The worker fits a copy of the set; the window stays live and the result is applied when it
    // arrives (collect_fit), as one step.
    fit_ = std::async(std::launch::async, [data = options_.data, set = session_.set(), o] { return fit_natural_data(*data, set, o); });
  }

  void collect_fit() {
    if (!fit_.valid() || fit_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    try {
      const FitOutcome r = fit_.get();
      session_.apply(r.changes, "fit to " + options_.data->describe());
      fit_lines_ = r;
      nlohmann::json lines = nlohmann::json::array();
      for (const FitLine& l : r.lines)
        lines.push_back({{"phoneme", arpabet(l.phoneme)}, {"before", l.before}, {"after", l.after}, {"iterations", l.iterations}});
      events_->print_only("fit_done", {{"measure", r.measure}, {"phonemes", lines}, {"changes", r.changes.size()},
                                       {"interrupted", r.interrupted}, {"steps", session_.steps()}});
      status_ = "fitted: " + std::to_string(r.changes.size()) + " targets (undo: Ctrl+Z)";
      after_change();
    } catch (const std::exception& e) {
      status_ = std::string("fit failed: ") + e.what();
      events_->print_only("fit_failed", {{"message", e.what()}});
    }
  }

  // --- the word ------------------------------------------------------------------------------

  void play() {
    try {
      if (!lesson_) {
        lesson_.emplace(tutor::Lesson::of_word(word_.data(), session_.set(), visemes_, {}));
        lesson_entry_ = word_.data();
        audio_pcm_.clear();
      }
    } catch (const InputError& e) {
      status_ = e.what();
      events_->print_only("word_refused", {{"entry", std::string(word_.data())}, {"message", e.what()}});
      return;
    }
    playback_.emplace(lesson_->frames(), lesson_->options().fps, lesson_->peak_frames());
    const TimePoint start = after_seconds(monotonic_now(), 0.15);
    if (audio_) {
      if (audio_pcm_.empty()) audio_pcm_ = tutor::played_pcm(*lesson_, audio_->format());
      audio_->stop();
      audio_->play_at(audio_pcm_, start);
    }
    playback_->play(start);
    events_->print_only("playback_start", {{"word", lesson_->word()}, {"frames", lesson_->frames()}, {"audio", audio_ != nullptr}});
    dirty_ = true;
  }

  void advance_playback() {
    if (!lesson_ || !playback_ || !playback_->playing()) return;
    const std::size_t k = playback_->frame_at(monotonic_now());
    if (k != shown_frame_) dirty_ = true;
    if (playback_->finished()) {
      nlohmann::json end = {{"word", lesson_->word()}, {"frames", lesson_->frames()}, {"word_duration_s", lesson_->segments().back().end_s}};
      if (audio_) {
        // The speech, as the runner reports a playback: how long it sounded and whether all of it.
        const runner::PlaybackReport r = audio_->wait_until_done(2.0);
        end["audio_duration_s"] = r.duration_s();
        end["audio_complete"] = r.completed;
      }
      events_->print_only("playback_end", end);
      playback_.reset();
      dirty_ = true;
    }
  }

  void wait_for_events() {
    if (playback_ && playback_->playing()) glfwWaitEventsTimeout(0.005);
    else glfwWaitEventsTimeout(fit_.valid() ? 0.05 : 0.1);
  }

  // --- the picture ---------------------------------------------------------------------------

  void redraw() {
    dirty_ = false;
    std::vector<double> values;
    std::string label;
    if (playback_ && lesson_) {
      shown_frame_ = playback_->current();
      values.assign(lesson_->values(shown_frame_).begin(), lesson_->values(shown_frame_).end());
      label = lesson_->word() + " frame " + std::to_string(shown_frame_ + 1);
    } else {
      values = session_.set().targets(phoneme_);
      label = "/" + std::string(arpabet(phoneme_)) + "/ at its targets";
    }
    std::vector<render::PointMark> overlay;
    const training::TongueObservation* seen = options_.data && overlay_on_ ? options_.data->observation(phoneme_) : nullptr;
    if (seen && !(playback_ && lesson_))
      for (const glm::dvec3& p : seen->points_mm) overlay.push_back({glm::vec3(p), {0.2f, 0.85f, 1.0f}, {0.0f, 0.2f, 0.3f}, 7.0f});
    picture_->upload(scene_->draw_tiled(values, {kViews.begin(), kViews.end()}, 2, overlay));
    contacts_ = scene_->contacts(values);
    shown_ = {{"label", label}, {"overlay_points", overlay.size()}, {"steps", session_.steps()}, {"modified", session_.modified()}};
    shown_pending_ = true;
  }

  // --- the windows ---------------------------------------------------------------------------

  void keys(const std::vector<tutor::KeyPress>& pressed) {
    for (const tutor::KeyPress& k : pressed) {
      const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
      if (ctrl && k.key == GLFW_KEY_S) save();
      else if (ctrl && k.key == GLFW_KEY_Z) undo(false);
      else if (ctrl && k.key == GLFW_KEY_Y) undo(true);
      else if (k.key == GLFW_KEY_SPACE) play();
      else if (k.key == GLFW_KEY_F) start_fit(false);
      else if (k.key == GLFW_KEY_O) {
        overlay_on_ = !overlay_on_;
        dirty_ = true;
      }
      else if (k.key == GLFW_KEY_ESCAPE) {
        // Unsaved edits are not lost to one key: the first Escape says so, the second quits.
        if (session_.modified() && !quit_asked_) {
          quit_asked_ = true;
          status_ = "unsaved edits: Escape again quits without saving (Ctrl+S saves)";
          events_->print_only("quit_refused", {{"changes", session_.changes().size()}});
        } else {
          quit_ = true;
        }
      }
    }
  }

  void sliders_window(int fb_h) {
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({static_cast<float>(kPanel_px), static_cast<float>(fb_h)});
    ImGui::Begin("parameters", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextWrapped("%s%s", session_.path().filename().string().c_str(), session_.modified() ? " (edited)" : "");
    ImGui::SetNextItemWidth(300);
    ImGui::InputText("##saveas", path_text_.data(), path_text_.size());
    ImGui::SameLine();
    if (ImGui::Button("save")) save();
    ImGui::BeginDisabled(!session_.can_undo());
    if (ImGui::Button("undo")) undo(false);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!session_.can_redo());
    if (ImGui::Button("redo")) undo(true);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("%s", session_.can_undo() ? ("undo: " + session_.undo_label()).c_str() : "nothing to undo");
    if (!status_.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, {1.0f, 0.8f, 0.45f, 1.0f});
      ImGui::TextWrapped("%s", status_.c_str());
      ImGui::PopStyleColor();
    }
    ImGui::Separator();
    phoneme_picker();
    ImGui::Separator();
    const ParameterSet& set = session_.set();
    nlohmann::json rects = nlohmann::json::array();
    auto slider = [&](std::size_t k) {
      const ParameterSpec& spec = set.parameters()[k];
      double v = set.definition(phoneme_, k).target;
      const double lo = spec.min, hi = spec.max;
      ImGui::SetNextItemWidth(kSlider_px);
      const bool changed = ImGui::SliderScalar(spec.name.c_str(), ImGuiDataType_Double, &v, &lo, &hi, unit_format(spec).c_str());
      if (ImGui::IsItemActivated()) {
        selected_ = k;
        continuing_ = false;
      }
      if (changed) {
        edit(k, Field::Target, v, continuing_);
        continuing_ = true;
      }
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      // The slider's frame (its label is to the right), in window pixels.
      rects.push_back({{"parameter", spec.name}, {"min", lo}, {"max", hi}, {"frame", {a.x, a.y, kSlider_px, b.y - a.y}}});
    };
    for (const Group& g : kGroups) {
      if (!ImGui::CollapsingHeader(g.name, ImGuiTreeNodeFlags_DefaultOpen)) continue;
      for (std::size_t k = 0; k < set.parameter_count(); ++k)
        if (g.holds(set.parameters()[k].name)) slider(k);
    }
    // A parameter of no group (a set with parameters of its own) is still a slider, under "other".
    std::vector<std::size_t> others;
    for (std::size_t k = 0; k < set.parameter_count(); ++k)
      if (std::none_of(kGroups.begin(), kGroups.end(), [&](const Group& g) { return g.holds(set.parameters()[k].name); })) others.push_back(k);
    if (!others.empty() && ImGui::CollapsingHeader("other", ImGuiTreeNodeFlags_DefaultOpen))
      for (const std::size_t k : others) slider(k);
    if (rects != slider_rects_) {
      slider_rects_ = rects;
      layout_changed_ = layout_changed_ || !slider_rects_.empty();
    }
    ImGui::End();
  }

  void phoneme_picker() {
    ImGui::SetNextItemWidth(90);
    if (ImGui::BeginCombo("phoneme", std::string(arpabet(phoneme_)).c_str())) {
      for (const Phoneme p : all_phonemes())
        if (ImGui::Selectable(std::string(arpabet(p)).c_str(), p == phoneme_)) {
          phoneme_ = p;
          continuing_ = false;
          playback_.reset();
          dirty_ = true;
          events_->print_only("phoneme", {{"phoneme", arpabet(p)}});
        }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::InputText("word", word_.data(), word_.size());
    if (lesson_ && std::string(word_.data()) != lesson_entry_ && !playback_) lesson_.reset();
    ImGui::SameLine();
    if (ImGui::Button("play (space)")) play();
  }

  void views_window(int fb_w) {
    ImGui::SetNextWindowPos({static_cast<float>(kPanel_px), 0});
    ImGui::SetNextWindowSize({static_cast<float>(fb_w - kPanel_px), static_cast<float>(2 * options_.view_height_px + 8 + 16)});
    ImGui::Begin("views", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar);
    picture_->show();
    ImGui::End();
  }

  void dominance_window(int fb_h) {
    const float top = static_cast<float>(2 * options_.view_height_px + 8 + 16);
    ImGui::SetNextWindowPos({static_cast<float>(kPanel_px), top});
    ImGui::SetNextWindowSize({static_cast<float>(options_.view_width_px), static_cast<float>(fb_h) - top});
    ImGui::Begin("dominance", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    const ParameterSet& set = session_.set();
    const std::size_t k = std::min(selected_, set.parameter_count() - 1);
    ImGui::Text("%s of /%s/ (click a slider to choose)", set.parameters()[k].name.c_str(), std::string(arpabet(phoneme_)).c_str());
    const Definition d = set.definition(phoneme_, k);
    for (const Field f : kAllFields) {
      if (f == Field::Target) continue;
      double v = field_value(d, f);
      const FieldRange r = field_range(set.parameters()[k], f);
      ImGui::SetNextItemWidth(250);
      const std::string label = std::string(field_key(f)) + "##dominance";
      const bool changed = ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &v, &r.min, &r.max, f == Field::PeakOffset ? "%.3f s" : "%.2f");
      if (ImGui::IsItemActivated()) continuing_ = false;
      if (changed) {
        edit(k, f, v, continuing_);
        continuing_ = true;
      }
    }
    // The dominance from 0.3 s before the segment's centre to 0.3 s after it (the peak at its offset).
    std::array<float, 121> curve{};
    for (std::size_t i = 0; i < curve.size(); ++i) curve[i] = static_cast<float>(dominance(d, -0.3 + 0.005 * static_cast<double>(i)));
    ImGui::PlotLines("##curve", curve.data(), static_cast<int>(curve.size()), 0, "dominance, -0.3 s .. +0.3 s", 0.0f,
                     static_cast<float>(std::max(d.alpha, 1e-3)) * 1.05f, {static_cast<float>(options_.view_width_px) - 30.0f, 56.0f});
    ImGui::End();
  }

  void data_window(int fb_w, int fb_h) {
    const float top = static_cast<float>(2 * options_.view_height_px + 8 + 16);
    const float left = static_cast<float>(kPanel_px + options_.view_width_px);
    ImGui::SetNextWindowPos({left, top});
    ImGui::SetNextWindowSize({static_cast<float>(fb_w) - left, static_cast<float>(fb_h) - top});
    ImGui::Begin("natural data and EPG", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    const training::EpgTarget* natural = nullptr;
    // The data and the fit on the left, the palatogram on the right.
    ImGui::BeginTable("data and epg", 2);
    ImGui::TableSetupColumn("data", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("epg", ImGuiTableColumnFlags_WidthFixed, 190.0f);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    if (!options_.data) {
      ImGui::TextDisabled("no natural data\n(--contours, --surfaces\nor --epg)");
    } else {
      const NaturalData& data = *options_.data;
      std::string have;
      for (const Phoneme p : data.phonemes()) have += " /" + std::string(arpabet(p)) + "/";
      ImGui::TextWrapped("%s:%s", data.describe().c_str(), have.c_str());
      for (const std::string& w : data.warnings()) ImGui::TextColored({1.0f, 0.8f, 0.45f, 1.0f}, "%s", w.c_str());
      if (ImGui::Checkbox("show over the head (O)", &overlay_on_)) dirty_ = true;
      ImGui::BeginDisabled(fit_.valid());
      if (ImGui::Button(("fit /" + std::string(arpabet(phoneme_)) + "/ (F)").c_str())) start_fit(false);
      ImGui::SameLine();
      if (ImGui::Button("fit all")) start_fit(true);
      ImGui::EndDisabled();
      if (fit_.valid()) {
        ImGui::SameLine();
        ImGui::TextUnformatted("fitting...");
        ImGui::SameLine();
        if (ImGui::Button("stop")) stop_fit_ = true;
      }
      for (const FitLine& l : fit_lines_.lines)
        ImGui::Text("/%s/ %s %.3f -> %.3f", std::string(arpabet(l.phoneme)).c_str(), fit_lines_.measure.c_str(), l.before, l.after);
      natural = data.epg_target(phoneme_);
    }
    ImGui::TableSetColumnIndex(1);
    ImGui::TextUnformatted(natural ? "EPG: ours filled,\nthe data's ringed" : "EPG (touched:\nfilled)");
    tutor::palatogram(grid_, contacts_, natural ? &natural->contact : nullptr);
    ImGui::EndTable();
    ImGui::End();
  }

  WorkbenchOptions options_;
  EditSession session_;
  tutor::InternalVisemes visemes_;
  std::unique_ptr<runner::EventLog> events_;
  std::unique_ptr<tutor::Scene> scene_;
  std::unique_ptr<runner::AudioOutput> audio_;
  std::optional<tutor::PictureTexture> picture_;
  std::vector<std::pair<int, int>> grid_;
  std::vector<bool> contacts_;

  Phoneme phoneme_;
  std::size_t selected_ = 0;      ///< the parameter whose dominance the second panel edits
  bool continuing_ = false;       ///< a slider is being dragged: its changes are one step
  std::array<char, 64> word_{};
  std::array<char, 512> path_text_{};
  std::string save_path_, status_, lesson_entry_;
  std::optional<tutor::Lesson> lesson_;
  std::optional<tutor::Playback> playback_;
  std::vector<float> audio_pcm_;
  std::size_t shown_frame_ = 0;

  std::future<FitOutcome> fit_;
  std::atomic<bool> stop_fit_{false};
  FitOutcome fit_lines_;
  bool overlay_on_ = true;

  nlohmann::json slider_rects_ = nlohmann::json::array();
  nlohmann::json shown_;
  bool dirty_ = true, quit_ = false, quit_asked_ = false, layout_changed_ = false, shown_pending_ = false;
};

}  // namespace

void WorkbenchOptions::validate() const {
  if (width_px < 1000 || height_px < 700) throw OptionError("width_px", "the window must be at least 1000x700");
  tutor::SceneOptions so;
  so.view_width_px = view_width_px;
  so.view_height_px = view_height_px;
  so.validate();
  if (kPanel_px + 2 * view_width_px + 8 > width_px)
    throw OptionError("view_width_px", "two views of " + std::to_string(view_width_px) + " px and the sliders need a window " +
                                           std::to_string(kPanel_px + 2 * view_width_px + 24) + " px wide");
  if (2 * view_height_px + 200 > height_px)
    throw OptionError("view_height_px", "two views of " + std::to_string(view_height_px) + " px and the panels below need a window " +
                                            std::to_string(2 * view_height_px + 200) + " px high");
  if (word.empty()) throw OptionError("word", "must not be empty");
}

int run_workbench_window(const std::filesystem::path& parameter_set, const WorkbenchOptions& options) {
  options.validate();
  EditSession session = EditSession::open(parameter_set);
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') throw InputError("DISPLAY", "is not set: the workbench's window needs a display");
  WorkbenchApp app(std::move(session), options);
  return app.run();
}

}  // namespace vl::workbench
