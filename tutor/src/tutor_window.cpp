// vl::tutor::run_tutor_window (tutor_window.hpp): GLFW (render::WindowContext) + Dear ImGui
// (its GLFW and OpenGL 3 backends, as the session runner uses them), the pictures drawn by
// tutor::Scene into its frame target in the window's context and shown as one texture.
#include "visemelab/tutor/tutor_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "caption.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/runner/audio_output.hpp"
#include "visemelab/runner/event_log.hpp"
#include "visemelab/runner/window.hpp"
#include "visemelab/tutor/imgui_shell.hpp"
#include "visemelab/tutor/lesson.hpp"
#include "visemelab/tutor/playback.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl::tutor {

namespace {

constexpr std::array<double, 4> kSpeeds = {1.0, 0.5, 0.25, 0.125};
constexpr std::array<TutorView, 4> kAllViews = {TutorView::Front, TutorView::Side, TutorView::SideCut, TutorView::Top};
constexpr int kPanel_px = 420;  ///< the controls' column on the left

enum class Mode { Word, Sound, Compare };

/// Every phoneme but silence, in the enum's order, for the sound picker.
std::vector<Phoneme> all_phonemes() {
  std::vector<Phoneme> out;
  for (std::size_t k = 0; k < kPhonemeCount; ++k)
    if (static_cast<Phoneme>(k) != Phoneme::SIL) out.push_back(static_cast<Phoneme>(k));
  return out;
}

std::string speed_name(double speed) { return speed == 1.0 ? "1" : "1/" + std::to_string(static_cast<int>(std::lround(1 / speed))); }

/// The window's whole state and its loop.
class TutorApp {
 public:
  TutorApp(const ParameterSet& set, const TutorWindowOptions& o)
      : options_(o),
        set_(set),
        visemes_(InternalVisemes::load(InternalVisemes::bundled_path())),
        phonemes_(all_phonemes()),
        events_(runner::EventLog::for_sink(o.events ? "-" : "")) {
    speed_ = o.speed;
    pause_at_peaks_ = o.pause_at_peaks;
    // Everything named on the command line is checked before the window opens.
    if (!o.word.empty()) {
      mode_ = Mode::Word;
      load_word(o.word);
    } else if (o.phoneme) {
      mode_ = Mode::Sound;
      phoneme_index_ = index_of_phoneme(*o.phoneme);
    } else if (!o.viseme.empty()) {
      mode_ = Mode::Sound;
      phoneme_index_ = index_of_phoneme(viseme_named(o.viseme, "viseme").representative);
    } else if (!o.compare.empty()) {
      if (o.compare.size() != 2) throw OptionError("compare", "names two internal visemes, got " + std::to_string(o.compare.size()));
      mode_ = Mode::Compare;
      compare_a_ = viseme_index(o.compare[0]);
      compare_b_ = viseme_index(o.compare[1]);
      compare_view_ = visemes_.visemes()[static_cast<std::size_t>(compare_a_)].views.front().view;
    } else {
      mode_ = Mode::Sound;
      phoneme_index_ = index_of_phoneme(visemes_.visemes().front().representative);
    }
    if (!o.views.empty()) {
      custom_views_ = true;
      lips_ = o.views.front().lips;
      for (const ViewChoice& v : o.views) view_on_[static_cast<std::size_t>(v.view)] = true;
    }
    word_text_.fill('\0');
    std::copy_n(o.word.begin(), std::min<std::size_t>(o.word.size(), word_text_.size() - 1), word_text_.begin());
  }

  int run() {
    render::WindowContext window(options_.width_px, options_.height_px, "visemelab tutor");
    SceneOptions so;
    so.view_width_px = options_.view_width_px;
    so.view_height_px = options_.view_height_px;
    so.head_shape = options_.head_shape;
    scene_ = std::make_unique<Scene>(set_, so);
    grid_ = scene_->electrode_grid();
    if (options_.audio) audio_ = runner::AudioOutput::open(options_.audio_device);
    ImGuiShell ui(window.window());
    picture_texture_.emplace();
    int fb_w = 0, fb_h = 0;
    window.framebuffer_size(fb_w, fb_h);
    events_->print_only("tutor_ready", {{"window", {fb_w, fb_h}}, {"mode", mode_name()}});
    if (options_.play && lesson_) start_playing();
    while (!window.should_close() && !quit_) {
      wait_for_events();
      advance_playback();
      keys(ui.take_keys());
      // A frame that could not be on the screen before the lesson's end is not drawn: the end
      // then comes on time (the picture takes longer than a frame on a software renderer).
      if (dirty_ && ends_before_drawn()) dirty_ = false;
      const bool redrawn = dirty_;
      if (dirty_) {
        const TimePoint t0 = monotonic_now();
        redraw();
        const double took_s = seconds_between(t0, monotonic_now());
        redraw_s_ = std::max(redraw_s_, took_s);
        recent_draws_s_[draws_++ % recent_draws_s_.size()] = took_s;
      }
      window.bind_default_framebuffer();
      ui.new_frame();
      controls(fb_h);
      picture_window(fb_w, fb_h);
      window.framebuffer_size(fb_w, fb_h);
      ui.render(fb_w, fb_h);
      window.swap_buffers();
      if (redrawn) after_present();
    }
    if (audio_) audio_->stop();
    picture_texture_.reset();
    scene_.reset();
    return 0;
  }

 private:
  // --- what is shown -------------------------------------------------------------------------

  int index_of_phoneme(Phoneme p) const {
    const auto it = std::find(phonemes_.begin(), phonemes_.end(), p);
    return it == phonemes_.end() ? 0 : static_cast<int>(it - phonemes_.begin());
  }
  const InternalViseme& viseme_named(const std::string& name, const std::string& field) const {
    const InternalViseme* v = visemes_.named(name);
    if (!v) {
      std::string known;
      for (const InternalViseme& x : visemes_.visemes()) known += (known.empty() ? "" : ", ") + x.name;
      throw OptionError(field, "'" + name + "' is not an internal viseme (" + known + ")");
    }
    return *v;
  }
  int viseme_index(const std::string& name) const {
    const InternalViseme& v = viseme_named(name, "compare");
    return static_cast<int>(&v - visemes_.visemes().data());
  }
  std::string mode_name() const { return mode_ == Mode::Word ? "word" : mode_ == Mode::Sound ? "sound" : "compare"; }

  void load_word(const std::string& word) {
    LessonOptions lo;
    lo.speed = speed_;
    lesson_.emplace(Lesson::of_word(word, set_, visemes_, lo));
    playback_.emplace(lesson_->frames(), lo.fps, lesson_->peak_frames());
    playback_->set_pause_at_peaks(pause_at_peaks_);
    audio_pcm_.clear();
    dirty_ = true;
  }

  /// The sound shown in Sound mode: the phoneme, or its viseme's phase.
  Phoneme sound() const {
    const Phoneme p = phonemes_[static_cast<std::size_t>(phoneme_index_)];
    const InternalViseme* v = visemes_.of(p);
    if (v && phase_ >= 0 && phase_ < static_cast<int>(v->phases.size())) return v->phases[static_cast<std::size_t>(phase_)].phoneme;
    return p;
  }

  std::vector<ViewChoice> chosen_views(const std::vector<ViewChoice>& natural) const {
    if (!custom_views_) return natural;
    std::vector<ViewChoice> out;
    for (const TutorView v : kAllViews)
      if (view_on_[static_cast<std::size_t>(v)]) out.push_back({v, lips_});
    return out.empty() ? natural : out;
  }

  /// The values and views of what is shown now, and the label of the segment or sound.
  void redraw() {
    dirty_ = false;
    std::vector<render::Image> pictures;
    info_viseme_ = nullptr;
    info_label_.clear();
    if (mode_ == Mode::Compare) {
      const InternalViseme& a = visemes_.visemes()[static_cast<std::size_t>(compare_a_)];
      const InternalViseme& b = visemes_.visemes()[static_cast<std::size_t>(compare_b_)];
      for (const InternalViseme* v : {&a, &b}) {
        render::Image img = scene_->draw(set_.targets(v->representative), {compare_view_, v->lips || lips_});
        draw_label(img, "/" + std::string(arpabet(v->representative)) + "/ " + v->name, 6, img.height_px - 34, 18.0);
        pictures.push_back(std::move(img));
      }
      shown_views_ = {{compare_view_, a.lips || b.lips}};
      info_label_ = a.name + " against " + b.name;
      contacts_.clear();
    } else {
      std::vector<double> values;
      std::vector<ViewChoice> natural;
      if (mode_ == Mode::Word && lesson_) {
        shown_frame_ = playback_->current();
        values.assign(lesson_->values(shown_frame_).begin(), lesson_->values(shown_frame_).end());
        natural = lesson_->views();
        info_viseme_ = lesson_->viseme_at(shown_frame_);
        const Phoneme p = lesson_->segments()[lesson_->segment_at(shown_frame_)].phoneme;
        info_label_ = lesson_->word() + ": /" + std::string(arpabet(p)) + "/";
      } else {
        const Phoneme p = sound();
        values = set_.targets(p);
        info_viseme_ = visemes_.of(phonemes_[static_cast<std::size_t>(phoneme_index_)]);
        natural = views_for(info_viseme_);
        info_label_ = "/" + std::string(arpabet(p)) + "/ at its targets";
      }
      shown_views_ = chosen_views(natural);
      // Two views a row: the window's picture area fits two 480 px views.
      pictures.push_back(scene_->draw_tiled(values, shown_views_, 2));
      contacts_ = scene_->contacts(values);
    }
    picture_ = beside(pictures);
    picture_texture_->upload(picture_);
  }

  /// Events for the picture just presented.
  void after_present() {
    const TimePoint now = monotonic_now();
    nlohmann::json views = nlohmann::json::array();
    for (const ViewChoice& v : shown_views_) views.push_back(view_name(v.view));
    nlohmann::json shown = {{"mode", mode_name()}, {"label", info_label_}, {"views", views},
                            {"picture_px", {picture_.width_px, picture_.height_px}}};
    if (mode_ == Mode::Word) shown["word_field"] = word_field_px_;
    if (mode_ == Mode::Word && lesson_) {
      shown["frame"] = shown_frame_;
      shown["frames"] = lesson_->frames();
      shown["speed"] = speed_;
    }
    if (!(playing_run_ && playback_->playing())) events_->print_only("shown", shown, now);
    if (playing_run_ && !first_shown_) {
      // The schedule's start, the first frame already on the screen.
      first_shown_ = playback_->origin();
      events_->print_only("playback_start", {{"word", lesson_->word()}, {"speed", speed_}, {"frames", lesson_->frames()},
                                             {"fps", lesson_->options().fps}, {"audio", audio_playing_},
                                             {"first_frame_shown_early_s", seconds_between(now, *first_shown_)}},
                          *first_shown_);
    }
    if (playing_run_) ++frames_shown_;
  }

  // --- playback ------------------------------------------------------------------------------

  void start_playing() {
    if (!lesson_) return;
    const bool with_audio = audio_ && (playback_->finished() || playback_->current() == 0);
    if (with_audio && audio_pcm_.empty()) {
      // The speech as the lesson plays it (slowed: time-stretched to last as long as the frames),
      // in the device's format. Done before the schedule's start is chosen: stretching a word by
      // 8 takes a noticeable moment.
      audio_pcm_ = played_pcm(*lesson_, audio_->format());
    }
    const TimePoint now = monotonic_now();
    // The schedule starts a little ahead, so that the first frame is on the screen (and the
    // audio stream armed) when it does: every frame is then late only by its drawing time.
    const TimePoint start = after_seconds(now, 0.15);
    if (with_audio) {
      audio_->play_at(audio_pcm_, start);
      audio_playing_ = true;
    }
    playback_->set_pause_at_peaks(pause_at_peaks_);
    playback_->play(start);
    playing_run_ = true;
    redraw_s_ = 0;
    first_shown_.reset();
    frames_shown_ = 0;
    dirty_ = true;
  }

  void stop_audio() {
    if (audio_ && audio_playing_) audio_->stop();
    audio_playing_ = false;
  }

  void toggle_play() {
    if (!lesson_) return;
    if (playback_->playing()) {
      playback_->pause();
      stop_audio();
      playing_run_ = false;
      dirty_ = true;
    } else {
      start_playing();
    }
  }

  void advance_playback() {
    if (!lesson_ || !playback_->playing()) return;
    const std::size_t before = shown_frame_;
    const std::size_t k = playback_->frame_at(monotonic_now());
    if (k != before) dirty_ = true;
    if (playback_->stopped_at_peak() < playback_->frames()) {
      stop_audio();
      const std::size_t seg = lesson_->segment_at(k);
      events_->print_only("peak", {{"frame", k}, {"segment", seg}, {"phoneme", arpabet(lesson_->segments()[seg].phoneme)}});
      playing_run_ = false;
      dirty_ = true;
    }
    if (playback_->finished()) {
      const TimePoint now = monotonic_now();
      const double expected_s = static_cast<double>(lesson_->frames()) / lesson_->options().fps;
      nlohmann::json end = {{"word", lesson_->word()}, {"speed", speed_}, {"frames", lesson_->frames()},
                            {"frames_shown", frames_shown_}, {"expected_s", expected_s},
                            {"word_duration_s", lesson_->segments().back().end_s},
                            {"slowest_picture_s", redraw_s_},
                            {"duration_s", first_shown_ ? seconds_between(*first_shown_, now) : 0.0}};
      if (audio_playing_) {
        // When the sound reached the DAC against the frames' schedule, and how long it lasted
        // (the runner's PlaybackReport): the speech, stretched when slowed, in step with the frames.
        const runner::PlaybackReport r = audio_->wait_until_done(2.0);
        end["audio_start_offset_s"] = seconds_between(playback_->origin(), r.first_sample_dac);
        end["audio_duration_s"] = r.duration_s();
        end["audio_complete"] = r.completed;
      }
      events_->print_only("playback_end", end, now);
      audio_playing_ = false;
      playing_run_ = false;
      dirty_ = true;
    }
  }

  bool ends_before_drawn() const {
    if (!lesson_ || !playback_->playing()) return false;
    const TimePoint end = after_seconds(playback_->origin(), static_cast<double>(lesson_->frames()) / lesson_->options().fps);
    // The slowest of the last pictures, not their average: a picture that takes longer than the
    // estimate would delay the end by the difference (a loaded machine's 20-80 ms pictures).
    const double estimate_s = std::max(0.03, *std::max_element(recent_draws_s_.begin(), recent_draws_s_.end()));
    return seconds_between(monotonic_now(), end) < estimate_s;
  }

  /// Sleeps until input, or while playing until the next frame is due.
  void wait_for_events() {
    if (lesson_ && playback_->playing()) {
      const double next_s = static_cast<double>(playback_->current() + 1) / lesson_->options().fps;
      const double wait_s = seconds_between(monotonic_now(), after_seconds(playback_->origin(), next_s));
      if (wait_s > 0) glfwWaitEventsTimeout(std::min(wait_s, 0.1));
      else glfwPollEvents();
    } else {
      glfwWaitEventsTimeout(0.05);
    }
  }

  void set_speed(double speed) {
    if (speed == speed_) return;
    speed_ = speed;
    stop_audio();
    playing_run_ = false;
    if (lesson_) load_word(lesson_->word());
  }

  void keys(const std::vector<KeyPress>& pressed) {
    const std::array<int, 4> speed_keys = {GLFW_KEY_1, GLFW_KEY_2, GLFW_KEY_4, GLFW_KEY_8};
    for (const KeyPress& press : pressed) {
      const int key = press.key;
      if (key == GLFW_KEY_ESCAPE) quit_ = true;
      if (mode_ != Mode::Word || !lesson_) continue;
      if (key == GLFW_KEY_SPACE) toggle_play();
      if (key == GLFW_KEY_RIGHT) step(1);
      if (key == GLFW_KEY_LEFT) step(-1);
      if (key == GLFW_KEY_P) {
        pause_at_peaks_ = !pause_at_peaks_;
        playback_->set_pause_at_peaks(pause_at_peaks_);
      }
      for (std::size_t i = 0; i < kSpeeds.size(); ++i)
        if (key == speed_keys[i]) set_speed(kSpeeds[i]);
    }
  }

  void step(int frames) {
    stop_audio();
    playing_run_ = false;
    playback_->step(frames);
    dirty_ = true;
  }

  // --- the window's parts ---------------------------------------------------------------------

  void controls(int fb_h) {
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({static_cast<float>(kPanel_px), static_cast<float>(fb_h)});
    ImGui::Begin("tutor", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    int mode = static_cast<int>(mode_);
    ImGui::TextUnformatted("Show");
    bool changed = ImGui::RadioButton("word", &mode, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("sound", &mode, 1);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("compare", &mode, 2);
    if (changed) {
      mode_ = static_cast<Mode>(mode);
      dirty_ = true;
    }
    ImGui::Separator();
    if (mode_ == Mode::Word) word_controls();
    if (mode_ == Mode::Sound) sound_controls();
    if (mode_ == Mode::Compare) compare_controls();
    ImGui::Separator();
    if (mode_ != Mode::Compare) view_controls();
    ImGui::Separator();
    info_panel();
    if (mode_ != Mode::Compare) epg_panel();
    ImGui::End();
  }

  void word_controls() {
    ImGui::SetNextItemWidth(200);
    // "##entry": the mode button above is "word" too, and one ID for two widgets breaks both.
    const bool enter = ImGui::InputText("word##entry", word_text_.data(), word_text_.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    // Where the field is, in window pixels ("shown" events), so that a test can click into it.
    word_field_px_ = {ImGui::GetItemRectMin().x, ImGui::GetItemRectMin().y, ImGui::GetItemRectSize().x, ImGui::GetItemRectSize().y};
    ImGui::SameLine();
    if (ImGui::Button("load") || enter) {
      try {
        load_word(word_text_.data());
        word_error_.clear();
        events_->print_only("word_loaded", {{"word", lesson_->word()}, {"frames", lesson_->frames()}});
      } catch (const InputError& e) {
        word_error_ = e.what();
        events_->print_only("word_refused", {{"entry", std::string(word_text_.data())}, {"message", word_error_}});
      }
    }
    if (!word_error_.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, {1.0f, 0.55f, 0.4f, 1.0f});
      ImGui::TextWrapped("%s", word_error_.c_str());
      ImGui::PopStyleColor();
    }
    if (!lesson_) return;
    if (ImGui::Button(playback_->playing() ? "pause (space)" : "play (space)")) toggle_play();
    ImGui::SameLine();
    if (ImGui::Button("<")) step(-1);
    ImGui::SameLine();
    if (ImGui::Button(">")) step(1);
    ImGui::SameLine();
    ImGui::Text("frame %zu / %zu", playback_->current() + 1, playback_->frames());
    ImGui::TextUnformatted("speed");
    for (const double s : kSpeeds) {
      ImGui::SameLine();
      if (ImGui::RadioButton(speed_name(s).c_str(), speed_ == s)) set_speed(s);
    }
    if (speed_ != 1.0) ImGui::TextDisabled("slowed: audio time-stretched (Rubber Band)");
    if (ImGui::Checkbox("pause at each peak (P)", &pause_at_peaks_)) playback_->set_pause_at_peaks(pause_at_peaks_);
  }

  void sound_controls() {
    ImGui::SetNextItemWidth(70);
    const std::string current(arpabet(phonemes_[static_cast<std::size_t>(phoneme_index_)]));
    if (ImGui::BeginCombo("sound", current.c_str())) {
      for (std::size_t i = 0; i < phonemes_.size(); ++i) {
        const std::string name(arpabet(phonemes_[i]));
        if (ImGui::Selectable(name.c_str(), static_cast<int>(i) == phoneme_index_)) {
          phoneme_index_ = static_cast<int>(i);
          phase_ = -1;
          dirty_ = true;
        }
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(170);
    if (ImGui::BeginCombo("viseme", "internal visemes")) {
      for (const InternalViseme& v : visemes_.visemes())
        if (ImGui::Selectable(v.name.c_str())) {
          phoneme_index_ = index_of_phoneme(v.representative);
          phase_ = -1;
          dirty_ = true;
        }
      ImGui::EndCombo();
    }
    const InternalViseme* v = visemes_.of(phonemes_[static_cast<std::size_t>(phoneme_index_)]);
    if (v && !v->phases.empty()) {
      ImGui::TextUnformatted("phase");
      for (std::size_t i = 0; i < v->phases.size(); ++i) {
        ImGui::SameLine();
        if (ImGui::RadioButton(v->phases[i].name.c_str(), phase_ == static_cast<int>(i) || (phase_ < 0 && i == 0))) {
          phase_ = static_cast<int>(i);
          dirty_ = true;
        }
      }
    }
  }

  void compare_controls() {
    auto pick = [&](const char* label, int& index) {
      ImGui::SetNextItemWidth(260);
      if (ImGui::BeginCombo(label, visemes_.visemes()[static_cast<std::size_t>(index)].name.c_str())) {
        for (std::size_t i = 0; i < visemes_.visemes().size(); ++i)
          if (ImGui::Selectable(visemes_.visemes()[i].name.c_str(), static_cast<int>(i) == index)) {
            index = static_cast<int>(i);
            dirty_ = true;
          }
        ImGui::EndCombo();
      }
    };
    pick("A", compare_a_);
    pick("B", compare_b_);
    ImGui::TextUnformatted("in the view");
    for (const TutorView v : kAllViews) {
      ImGui::SameLine();
      if (ImGui::RadioButton(view_name(v).c_str(), compare_view_ == v)) {
        compare_view_ = v;
        dirty_ = true;
      }
    }
  }

  void view_controls() {
    if (ImGui::Checkbox("choose the views", &custom_views_)) dirty_ = true;
    if (!custom_views_) return;
    for (const TutorView v : kAllViews) {
      bool on = view_on_[static_cast<std::size_t>(v)];
      if (ImGui::Checkbox(view_name(v).c_str(), &on)) {
        view_on_[static_cast<std::size_t>(v)] = on;
        dirty_ = true;
      }
      ImGui::SameLine();
    }
    if (ImGui::Checkbox("lips", &lips_)) dirty_ = true;
  }

  void info_panel() {
    ImGui::TextUnformatted(info_label_.c_str());
    if (!info_viseme_) return;
    ImGui::Text("%s", info_viseme_->name.c_str());
    ImGui::TextColored({0.7f, 0.9f, 1.0f, 1.0f}, "for the child");
    ImGui::TextWrapped("%s", info_viseme_->child.c_str());
    ImGui::TextColored({0.7f, 0.9f, 1.0f, 1.0f}, "for the therapist");
    ImGui::TextWrapped("%s", info_viseme_->therapist.c_str());
  }

  void epg_panel() {
    ImGui::Separator();
    ImGui::TextUnformatted("EPG (touched: filled)");
    palatogram(grid_, contacts_);
  }

  void picture_window(int fb_w, int fb_h) {
    ImGui::SetNextWindowPos({static_cast<float>(kPanel_px), 0});
    ImGui::SetNextWindowSize({static_cast<float>(fb_w - kPanel_px), static_cast<float>(fb_h)});
    ImGui::Begin("views", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                     ImGuiWindowFlags_HorizontalScrollbar);
    picture_texture_->show();
    ImGui::End();
  }

  TutorWindowOptions options_;
  const ParameterSet& set_;
  InternalVisemes visemes_;
  std::vector<Phoneme> phonemes_;
  std::unique_ptr<runner::EventLog> events_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<runner::AudioOutput> audio_;
  std::vector<float> audio_pcm_;
  bool audio_playing_ = false;
  std::vector<std::pair<int, int>> grid_;
  std::vector<bool> contacts_;

  Mode mode_ = Mode::Sound;
  std::array<char, 64> word_text_{};
  std::string word_error_;
  std::array<float, 4> word_field_px_{};  ///< x, y, width, height
  std::optional<Lesson> lesson_;
  std::optional<Playback> playback_;
  double speed_ = 1.0;
  bool pause_at_peaks_ = false;
  int phoneme_index_ = 0, phase_ = -1;
  int compare_a_ = 1, compare_b_ = 2;
  TutorView compare_view_ = TutorView::SideCut;
  bool custom_views_ = false, lips_ = true;
  std::array<bool, 4> view_on_{};

  bool dirty_ = true, quit_ = false, playing_run_ = false;
  double redraw_s_ = 0;  ///< the slowest picture drawn in this playback (reported at its end)
  std::array<double, 6> recent_draws_s_{};  ///< how long the last pictures took
  std::size_t draws_ = 0;
  std::size_t shown_frame_ = 0, frames_shown_ = 0;
  std::optional<TimePoint> first_shown_;
  std::vector<ViewChoice> shown_views_;
  const InternalViseme* info_viseme_ = nullptr;
  std::string info_label_;
  render::Image picture_;
  std::optional<PictureTexture> picture_texture_;
};

}  // namespace

void TutorWindowOptions::validate() const {
  if (width_px < 800 || height_px < 500) throw OptionError("width_px", "the window must be at least 800x500");
  SceneOptions so;
  so.view_width_px = view_width_px;
  so.view_height_px = view_height_px;
  so.validate();
  LessonOptions lo;
  lo.speed = speed;
  lo.validate();
  const int given = !word.empty() + (phoneme ? 1 : 0) + !viseme.empty() + !compare.empty();
  if (given > 1) throw OptionError("word", "show one thing at a time: a word, a phoneme, a viseme or a comparison");
  if (play && word.empty()) throw OptionError("play", "plays a word: name one");
}

int run_tutor_window(const ParameterSet& set, const TutorWindowOptions& options) {
  options.validate();
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    throw InputError("DISPLAY", "is not set: the tutor's window needs a display (--pictures and --export need none)");
  TutorApp app(set, options);
  return app.run();
}

}  // namespace vl::tutor
