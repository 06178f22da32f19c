// visemelab-requires: vl_synthesis vl_speech
// `visemelab tracks`: segments (from espeak-ng via --text, or a file) -> coarticulated
// control-parameter tracks CSV; `--words LIST -o DIR` does a whole word list in one process
// (DIR/<word>.csv each). Glue over vl_synthesis and vl_speech.
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "command_registry.hpp"
#include "parameter_set_option.hpp"
#include "utterance_options.hpp"
#include "visemelab/synthesis/coarticulation.hpp"
#include "word_list_option.hpp"

namespace {

struct Options {
  vl::cli::UtteranceOptions utterance;
  std::string words_path;
  std::string params_path;
  std::string model = "cohen-massaro";
  double rate = 1.0;
  double fps = 100.0;
  std::string output;
};

// The tracks of one utterance under the command's set, model, rate and frame rate.
class TrackMaker {
 public:
  explicit TrackMaker(const Options& o)
      : set_(vl::cli::load_parameter_set_option(o.params_path)),
        model_(vl::make_coarticulation_model(o.model)),
        rate_(o.rate),
        fps_(o.fps) {}
  vl::Tracks operator()(const vl::Segments& segments) const {
    const vl::Segments scaled = vl::scale_rate(segments, rate_);
    return model_->evaluate(set_, scaled, vl::frame_times(scaled.back().end_s, fps_));
  }
  /// "16 parameters, model cohen-massaro, set baseline" for the closing message.
  std::string description(const std::string& model_name) const {
    return std::to_string(set_.parameter_count()) + " parameters, model " + model_name + ", set " + set_.name();
  }

 private:
  vl::ParameterSet set_;
  std::unique_ptr<vl::CoarticulationModel> model_;
  double rate_;
  double fps_;
};

// A batch file: written to "<path>.partial-<pid>" and renamed onto path, so no half-written file
// ever has its final name, but without AtomicFile's two fsyncs per file: on this machine each
// fsync took 10-30 ms, which for the 264-word list would be most of the run. A power loss may
// therefore lose recently written files (rerun the batch); an error never leaves a partial one.
void write_unsynced(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::path temp = path;
  temp += ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) {
      std::filesystem::remove(temp);
      throw std::runtime_error("cannot write " + temp.string());
    }
  }
  std::filesystem::rename(temp, path);
}

// --words LIST -o DIR: every word is checked and synthesised before the first file is written,
// so bad input leaves DIR as it was.
int write_word_list(const Options& o, const TrackMaker& make) {
  const vl::Lexicon& lexicon = vl::Lexicon::bundled();
  const auto words = vl::cli::load_lexicon_words(o.words_path, lexicon);
  const std::filesystem::path dir = o.output;
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw vl::InputError(o.output, "with --words, -o names a directory, and this is a file");
  std::vector<std::string> csv;
  std::size_t frames = 0;
  for (const auto& w : words) {
    const vl::Tracks tracks = make(vl::to_segments(vl::synthesize_word(w.word, &lexicon)));
    frames += tracks.frames();
    std::ostringstream text;
    vl::write_tracks_csv(text, tracks);
    csv.push_back(std::move(text).str());
  }
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < words.size(); ++i) write_unsynced(dir / (words[i].word + ".csv"), csv[i]);
  std::cerr << "wrote " << words.size() << " tracks files to " << dir.string() << "/ (" << frames << " frames, "
            << make.description(o.model) << ")\n";
  return 0;
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  o->utterance.add_to(cmd, "A word; segments from espeak-ng durations with 0.15 s of sil before and after",
                      "Segments file (.csv phoneme,start_s,end_s or Praat .TextGrid)");
  auto* words = cmd.add_option("--words", o->words_path,
                               "Word list (one lexicon word a line): writes DIR/<word>.csv for each, in one process");
  words->excludes(cmd.get_option("--text"))->excludes(cmd.get_option("--segments"));
  vl::cli::add_parameter_set_option(cmd, o->params_path);
  cmd.add_option("--model", o->model, "Coarticulation model")->check(CLI::IsMember(vl::coarticulation_model_names()));
  cmd.add_option("--rate", o->rate, "Speaking-rate factor: every duration is divided by R (2 = twice as fast)");
  cmd.add_option("--fps", o->fps, "Output frames per second");
  cmd.add_option("-o,--output", o->output,
                 "Tracks CSV to write (time_s + one column per parameter); with --words, the directory DIR")
      ->required();
  cmd.footer(
      "Examples:\n"
      "  visemelab tracks --text stew -o stew.csv\n"
      "  visemelab tracks --segments stew.TextGrid --model ogival --rate 2 -o stew_fast.csv\n"
      "  visemelab tracks --words wordlists/test_words.txt -o tracks/     # tracks/bat.csv, ...");
  return [o] {
    const TrackMaker make(*o);
    if (!o->words_path.empty()) return write_word_list(*o, make);
    const vl::cli::Utterance utterance = o->utterance.load("tracks");
    const vl::Tracks tracks = make(utterance.segments);
    vl::write_tracks_csv(o->output, tracks);
    std::cerr << "wrote " << o->output << " (" << tracks.frames() << " frames, " << make.description(o->model) << ")\n";
    return 0;
  };
}

const vl::cli::Registration reg{"tracks", "Coarticulated control-parameter tracks (CSV) for a word, a segments file or a word list", setup};

}  // namespace
