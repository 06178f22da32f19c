// visemelab-requires: vl_alignment vl_speech
// `visemelab align`: phoneme boundaries of natural recordings of known words (vl_alignment):
// `--wav REC.wav --text WORD -o OUT` for one file, `--words LIST --recordings DIR -o OUTDIR` for
// a list (DIR/<word>.wav, or the word's video, each). Writes segments CSV with a confidence column, or TextGrids.
#include <iostream>
#include <memory>
#include <set>

#include "command_registry.hpp"
#include "option_flags.hpp"
#include "visemelab/alignment/aligner.hpp"
#include "visemelab/alignment/alignment_output.hpp"
#include "visemelab/alignment/natural_recordings.hpp"
#include "word_list_option.hpp"

namespace {

struct Options {
  std::string wav;
  std::string text;
  std::vector<std::string> word_lists;
  std::string recordings;
  std::string output;
  bool textgrid = false;
  vl::align::AlignOptions align;
};

const vl::cli::FieldFlags kFlags = {{"min_confidence", "--min-confidence"}};

struct Job {
  std::string word;
  std::filesystem::path wav;     ///< the recording (WAV or video); empty if the folder has none
  std::filesystem::path folder;  ///< --recordings
  std::string list_line;         ///< "LIST:3" for messages, "--wav" for the one-file form
};

// Every recording is read (and its header checked) before anything is aligned or written.
std::vector<vl::align::AlignItem> read_all(const std::vector<Job>& jobs) {
  std::vector<vl::align::AlignItem> items;
  for (const Job& j : jobs) {
    if (j.wav.empty())
      throw vl::InputError(j.list_line, "no recording of '" + j.word + "': " + (j.folder / (j.word + ".wav")).string() +
                                            " does not exist, nor a video of it (.mp4, .mov, ...)");
    if (!std::filesystem::exists(j.wav)) throw vl::InputError("--wav", j.wav.string() + " does not exist");
    items.push_back({j.word, vl::align::read_word_recording(j.wav)});
  }
  return items;
}

std::vector<Job> jobs_of(const Options& o, const vl::Lexicon& lexicon) {
  std::vector<Job> jobs;
  if (!o.text.empty()) {
    if (o.wav.empty() || !o.word_lists.empty() || !o.recordings.empty())
      throw vl::InputError("align", "--text WORD goes with --wav REC.wav (and not with --words or --recordings)");
    if (!lexicon.contains(o.text))
      throw vl::InputError("--text", "'" + o.text + "' is not in the lexicon (" + lexicon.path().string() +
                                         "); alignment needs the lexicon's pronunciation");
    jobs.push_back({vl::Lexicon::normalise(o.text), o.wav, "", "--wav"});
    return jobs;
  }
  if (o.word_lists.empty()) throw vl::InputError("align", "give --wav REC.wav --text WORD, or --words LIST --recordings DIR");
  if (o.recordings.empty()) throw vl::InputError("--recordings", "--words LIST needs the recordings folder --recordings DIR");
  if (!o.wav.empty()) throw vl::InputError("--wav", "goes with --text, not with --words");
  if (!std::filesystem::is_directory(o.recordings))
    throw vl::InputError("--recordings", o.recordings + " is not a folder");
  std::set<std::string> seen;
  for (const std::string& list : o.word_lists)
    for (const auto& w : vl::cli::load_lexicon_words(list, lexicon))  // names LIST:line of a missing word
      if (seen.insert(w.word).second)
        jobs.push_back({w.word, vl::align::word_recording_file(o.recordings, w.word), o.recordings,
                        list + ":" + std::to_string(w.line)});
  return jobs;
}

void report(const std::vector<vl::align::WordAlignment>& results) {
  std::size_t flagged = 0;
  for (const auto& a : results)
    if (a.status != vl::align::AlignStatus::Ok) {
      ++flagged;
      std::cerr << "visemelab align: warning: " << vl::align::flag_message(a) << "\n";
    }
  std::cerr << "aligned " << results.size() << (results.size() == 1 ? " recording" : " recordings");
  if (flagged) std::cerr << ", " << flagged << " flagged (status and confidence in the output)";
  std::cerr << "\n";
}

int run(const Options& o) {
  vl::cli::validated(o.align, kFlags);
  const vl::Lexicon& lexicon = vl::Lexicon::bundled();
  const std::vector<Job> jobs = jobs_of(o, lexicon);
  const bool batch = o.text.empty();
  const std::filesystem::path out(o.output);
  if (batch && std::filesystem::exists(out) && !std::filesystem::is_directory(out))
    throw vl::InputError(o.output, "with --words, -o names a folder, and this is a file");
  if (!batch && std::filesystem::is_directory(out)) throw vl::InputError(o.output, "-o names a folder; give a file name");
  const std::vector<vl::align::AlignItem> items = read_all(jobs);
  const vl::align::Aligner aligner(lexicon, o.align);
  const std::vector<vl::align::WordAlignment> results = aligner.align(items);

  auto write_one = [&](const std::filesystem::path& path, const vl::align::WordAlignment& a) {
    if (o.textgrid) vl::write_textgrid(path, vl::align::to_textgrid(a));
    else vl::align::write_alignment_csv(path, a);
  };
  if (!batch) {
    write_one(out, results.front());
  } else {
    std::filesystem::create_directories(out);
    std::vector<std::string> files;
    for (const auto& a : results) {
      files.push_back(a.word + (o.textgrid ? ".TextGrid" : ".csv"));
      write_one(out / files.back(), a);
    }
    vl::align::write_alignment_summary(out / "alignment.csv", results, files);
  }
  report(results);
  return 0;
}

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--wav", o->wav, "The recording to align: RIFF WAV (PCM or float, 16 kHz or more is best), or a video whose sound ffmpeg extracts");
  cmd.add_option("--text", o->text, "The word spoken in --wav (a lexicon word)");
  cmd.add_option("--words", o->word_lists, "Word list(s) (one lexicon word a line); with --recordings DIR")
      ->take_all();
  cmd.add_option("--recordings", o->recordings,
                 "The natural talker's recordings folder: DIR/<word>.wav, else the word's video DIR/<word>.mp4, "
                 ".mov, ... (its sound through ffmpeg), for every word of the lists");
  cmd.add_option("-o,--output", o->output,
                 "Segments file to write (with --text), or the folder for OUT/<word>.csv and OUT/alignment.csv "
                 "(with --words)")
      ->required();
  cmd.add_flag("--textgrid", o->textgrid,
               "Write Praat TextGrids (tiers words, phones, confidence, alignment) instead of segments CSV");
  cmd.add_option("--min-confidence", o->align.min_confidence,
                 "Flag a word whose confidence is below this (0-1; default 0.4)");
  cmd.footer(
      "The boundaries come from dynamic time warping of MFCCs of the recording against espeak-ng's\n"
      "rendering of the lexicon pronunciation, whose boundaries are known (docs/formats.md §3,\n"
      "\"Aligned recordings\"). The output has the lexicon's phonemes, sil before and after, and a\n"
      "confidence per segment. A silent recording, one far shorter than the word, or one that fits\n"
      "the word no better than other words is written with its status and confidence and a warning\n"
      "on stderr. Unreadable files, bad WAV headers, words outside the lexicon and missing\n"
      "recordings are errors (exit 2) and nothing is written.\n"
      "Examples:\n"
      "  visemelab align --wav stew.wav --text stew -o stew.csv\n"
      "  visemelab align --wav stew.wav --text stew --textgrid -o stew.TextGrid\n"
      "  visemelab align --words wordlists/test_words.txt --recordings /lab/recordings -o aligned/\n"
      "  visemelab tracks --segments aligned/stew.csv -o stew-tracks.csv   # the talker's own timing");
  return [o] { return run(*o); };
}

const vl::cli::Registration reg{"align", "Phoneme boundaries of natural recordings of known words", setup};

}  // namespace
