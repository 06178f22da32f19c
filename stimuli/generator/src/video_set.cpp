#include "visemelab/stimuli/video_set.hpp"

#include <algorithm>
#include <map>

#include "visemelab/common/error.hpp"
#include "visemelab/common/progress.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/media/decoded_clip.hpp"

namespace vl {

VideoSetReport build_video_set(const std::vector<std::string>& words, const TalkerSpec& talker,
                               const VideoSetOptions& options, const std::filesystem::path& out_dir) {
  talker.validate();
  if (!std::filesystem::is_directory(talker.source))
    throw InputError(talker.source.string(), "recordings folder of talker '" + talker.name + "' does not exist");
  VideoSetReport report;
  std::vector<std::string> problems;
  std::vector<ManifestEntry> entries;
  std::map<std::string, std::filesystem::path> sources;
  StderrProgress progress("stimuli " + talker.name, words.size(), options.quiet);
  for (const auto& word : words) {
    const auto file = find_recording(talker.source, word);
    if (file.empty()) {
      report.missing_words.push_back(word);
      progress.step(word + " (missing)");
      continue;
    }
    try {
      // Decoding every frame and the audio is the only sound check of a recording: a container
      // can open and still be truncated mid-stream.
      media::AudioFormat mono{22050, 1};
      media::DecodedClip clip = media::decode_clip(file, &mono);
      if (clip.frames.empty()) throw InputError(file.string(), "no video frames decoded");
      if (clip.audio.empty()) throw InputError(file.string(), "no audio samples decoded");
      ManifestEntry e;
      e.word = word;
      e.talker = talker.name;
      e.sha256 = sha256_file(file);
      e.duration_s = clip.video_duration_s();
      e.frames = static_cast<int>(clip.frames.size());
      e.fps = clip.fps;
      e.software_version = software_version();
      entries.push_back(e);
      sources[word] = file;
    } catch (const InputError& err) {
      problems.push_back(err.what());
    }
    progress.step(word);
  }
  progress.finish();
  std::string message;
  for (const auto& p : problems) message += "\n  " + p;
  if (!report.missing_words.empty() && !options.allow_missing) {
    std::string missing = "no recording in " + talker.source.string() + " for " +
                          std::to_string(report.missing_words.size()) + " word(s):";
    for (const auto& w : report.missing_words) missing += " " + w;
    // Only missing words: allow_missing would build the set, so the error names that option.
    if (problems.empty())
      throw OptionError("allow_missing", "is off and there is " + missing +
                                             "; stimulus set refused, nothing written (turn it on to build the set "
                                             "without those words)");
    message += "\n  " + missing;
  }
  if (!message.empty()) throw InputError(talker.source.string(), "stimulus set refused, nothing written:" + message);

  StimulusManifest manifest = std::filesystem::exists(out_dir / StimulusManifest::kFileName)
                                  ? StimulusManifest::load(out_dir)
                                  : StimulusManifest(out_dir);
  std::filesystem::create_directories(out_dir);
  const auto out_abs = std::filesystem::absolute(out_dir);
  for (auto& e : entries) {
    const auto& src = sources[e.word];
    if (options.copy) {
      const auto rel = std::filesystem::path(e.word) / src.filename();
      std::filesystem::create_directories(out_dir / e.word);
      std::filesystem::copy_file(src, out_dir / rel, std::filesystem::copy_options::overwrite_existing);
      e.clip = rel;
    } else {
      e.clip = std::filesystem::relative(std::filesystem::absolute(src), out_abs);
    }
    manifest.add(e);
  }
  manifest.save();
  report.clips = entries.size();
  return report;
}

}  // namespace vl
