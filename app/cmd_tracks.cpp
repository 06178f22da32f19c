// visemelab-requires: vl_synthesis vl_speech
// `visemelab tracks`: segments (from espeak-ng via --text, or a file) -> coarticulated
// control-parameter tracks CSV. Glue over vl_synthesis and vl_speech.
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "parameter_set_option.hpp"
#include "utterance_options.hpp"
#include "visemelab/synthesis/coarticulation.hpp"

namespace {

struct Options {
  vl::cli::UtteranceOptions utterance;
  std::string params_path;
  std::string model = "cohen-massaro";
  double rate = 1.0;
  double fps = 100.0;
  std::string output;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  o->utterance.add_to(cmd, "A word; segments from espeak-ng durations with 0.15 s of sil before and after",
                      "Segments file (.csv phoneme,start_s,end_s or Praat .TextGrid)");
  vl::cli::add_parameter_set_option(cmd, o->params_path);
  cmd.add_option("--model", o->model, "Coarticulation model")->check(CLI::IsMember(vl::coarticulation_model_names()));
  cmd.add_option("--rate", o->rate, "Speaking-rate factor: every duration is divided by R (2 = twice as fast)");
  cmd.add_option("--fps", o->fps, "Output frames per second");
  cmd.add_option("-o,--output", o->output, "Tracks CSV to write (time_s + one column per parameter)")->required();
  cmd.footer(
      "Examples:\n"
      "  visemelab tracks --text stew -o stew.csv\n"
      "  visemelab tracks --segments stew.TextGrid --model ogival --rate 2 -o stew_fast.csv");
  return [o] {
    const vl::cli::Utterance utterance = o->utterance.load("tracks");
    const vl::ParameterSet set = vl::cli::load_parameter_set_option(o->params_path);
    const vl::Segments segments = vl::scale_rate(utterance.segments, o->rate);
    auto model = vl::make_coarticulation_model(o->model);
    auto times = vl::frame_times(segments.back().end_s, o->fps);
    vl::write_tracks_csv(o->output, model->evaluate(set, segments, times));
    std::cerr << "wrote " << o->output << " (" << times.size() << " frames, " << set.parameter_count()
              << " parameters, model " << o->model << ", set " << set.name() << ")\n";
    return 0;
  };
}

const vl::cli::Registration reg{"tracks", "Coarticulated control-parameter tracks (CSV) for a word or a segments file", setup};

}  // namespace
