// The stimulus-set manifest: DIR/manifest.csv, one row per clip of a stimulus set.
//
// A stimulus set is a folder of clips (one per word and talker) and this index of them. The
// runner looks clips up by (word, talker) and, before the first trial, verifies that every clip
// a session needs exists and still has the SHA-256 the manifest recorded (the runner's preflight, docs/formats.md §7).
// Columns, exactly and in this order (docs/formats.md §6.1):
//   word,talker,clip,audio,sha256,duration_s,frames,fps,parameter_set,parameter_set_sha256,software_version
// and, in a set holding a clip timed to a natural recording (`stimuli --timing-from`), four more:
//   timing_set,timing_talker,timing_recording_sha256,timing_alignment_sha256
// and, last, in a set holding a clip drawn with a reshaped talker's head (`stimuli --head`):
//   head_sha256
// `clip` and `audio` are relative to the manifest's folder (`audio` may be empty when the
// clip's own audio stream is the feedback sound); `sha256` is that of the clip file.
//
//   vl::StimulusManifest set = vl::StimulusManifest::load("stimuli/baseline");  // dir or .csv
//   const vl::ManifestEntry* e = set.find("bin", "baseline");
//   std::filesystem::path clip = set.clip_path(*e);          // absolute-ish: folder / e->clip
//   for (const auto& p : set.verify()) std::cerr << p.to_string() << "\n";
//
//   vl::StimulusManifest out(dir);  out.add(entry);  out.save();   // atomic write
#pragma once
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vl {

/// One row of manifest.csv.
struct ManifestEntry {
  std::string word;
  std::string talker;
  std::filesystem::path clip;          ///< relative to the manifest's folder
  std::filesystem::path audio;         ///< relative to the manifest's folder; may be empty
  std::string sha256;                  ///< of the clip file, 64 lower-case hex digits
  double duration_s = 0.0;
  int frames = 0;
  double fps = 0.0;
  std::string parameter_set;           ///< name or file of the parameter set ("" for natural video)
  std::string parameter_set_sha256;    ///< "" for natural video
  std::string software_version;        ///< of the program that made the row
  // A clip timed to a natural recording (all four set, or all four empty):
  std::filesystem::path timing_set{};  ///< the natural set's folder, relative to the manifest's folder
  std::string timing_talker{};         ///< the natural talker whose recording of the word timed the clip
  std::string timing_recording_sha256{};  ///< of that recording (the natural row's sha256 when timed)
  std::string timing_alignment_sha256{};  ///< of the alignment beside the clip (timing_alignment_path)
  /// Of the talker file whose head drew the clip (clip.json's head_sha256); empty: the canonical head.
  std::string head_sha256{};
  bool timed() const { return !timing_talker.empty(); }
};

/// A problem found by verification; always names the file concerned.
struct ManifestProblem {
  std::filesystem::path file;          ///< the clip, audio or manifest file
  std::string problem;                 ///< "missing", "sha256 is abc..., manifest says def..."
  std::string to_string() const;       ///< "<file>: <problem>"
};

class StimulusManifest {
 public:
  /// The file name inside a stimulus-set folder.
  static constexpr std::string_view kFileName = "manifest.csv";
  /// The pinned column order; timing_columns() follow them in a set with a timed clip.
  static const std::vector<std::string>& columns();
  static const std::vector<std::string>& timing_columns();
  /// The alignment file of a timed clip: "timing.csv" beside the clip.
  static constexpr std::string_view kTimingFileName = "timing.csv";

  /// An empty manifest for a set in `folder` (nothing is read or written yet).
  explicit StimulusManifest(std::filesystem::path folder);

  /// Reads `path`, a stimulus-set folder or its manifest.csv. Throws InputError naming the file,
  /// line and column for a wrong header, a bad number, a bad hash, an absolute or empty clip
  /// path, or a duplicate (word, talker).
  static StimulusManifest load(const std::filesystem::path& path);

  /// Adds a row, replacing an existing row with the same (word, talker). Validates like load().
  void add(ManifestEntry entry);
  /// Writes folder()/manifest.csv atomically (rows sorted by talker, then word, so that the
  /// same set always gives the same bytes). Creates the folder if needed.
  void save() const;

  /// The row for (word, talker), or nullptr. Word comparison is case-insensitive.
  const ManifestEntry* find(std::string_view word, std::string_view talker) const;
  const std::vector<ManifestEntry>& entries() const { return entries_; }
  /// Distinct talkers in the set, sorted.
  std::vector<std::string> talkers() const;

  const std::filesystem::path& folder() const { return folder_; }
  std::filesystem::path manifest_path() const { return folder_ / kFileName; }
  std::filesystem::path clip_path(const ManifestEntry& e) const { return folder_ / e.clip; }
  /// folder()/audio, or an empty path when the row has no separate audio file.
  std::filesystem::path audio_path(const ManifestEntry& e) const;
  /// The alignment a timed clip was timed with: timing.csv beside the clip.
  std::filesystem::path timing_alignment_path(const ManifestEntry& e) const {
    return clip_path(e).parent_path() / kTimingFileName;
  }
  /// SHA-256 of manifest.csv as loaded ("" for a manifest built in memory and not yet saved).
  const std::string& sha256() const { return sha256_; }

  /// Checks every row: clip exists and hashes to `sha256`, audio (if any) exists.
  std::vector<ManifestProblem> verify() const;
  /// Checks only the rows for these (word, talker) pairs; a pair without a row is a problem too
  /// (named by the manifest file).
  std::vector<ManifestProblem> verify(std::span<const std::pair<std::string, std::string>> needed) const;

 private:
  void check_entry(const ManifestEntry& e, const std::string& where) const;
  std::filesystem::path folder_;
  std::vector<ManifestEntry> entries_;
  mutable std::string sha256_;   // updated by save()
};

/// A clip found in one of several stimulus sets (the runner's --stimuli DIR[,DIR...]).
struct ResolvedStimulus {
  const StimulusManifest* set = nullptr;
  const ManifestEntry* entry = nullptr;
  std::filesystem::path clip;          ///< set->clip_path(*entry)
  std::filesystem::path audio;         ///< set->audio_path(*entry), may be empty
};

/// The first set (in order) holding (word, talker), or nullopt.
std::optional<ResolvedStimulus> find_stimulus(std::span<const StimulusManifest> sets,
                                              std::string_view word, std::string_view talker);

/// Preflight over several sets: every needed (word, talker) must be in some set, and its clip
/// must exist and match its hash. A clip timed to a natural recording must also still have its
/// alignment (timing.csv hashing to timing_alignment_sha256), and when one of the sets holds
/// (word, timing_talker), that row's sha256 must equal timing_recording_sha256: the natural
/// clip shown beside the synthetic one is the recording that timed it. Empty result = ready.
std::vector<ManifestProblem> verify_stimuli(std::span<const StimulusManifest> sets,
                                            std::span<const std::pair<std::string, std::string>> needed);

}  // namespace vl
