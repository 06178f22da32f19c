#include "visemelab/stimuli/manifest.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <system_error>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool is_sha256_hex(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

// Manifest paths are relative to the set's folder, so a set can be moved or copied whole.
// Rendered clips stay inside it; a natural talker's recordings referenced in place (stimuli
// without --copy) are reached through "..", and such a set moves together with them.
bool is_relative(const std::filesystem::path& p) { return !p.empty() && !p.is_absolute(); }

}  // namespace

std::string ManifestProblem::to_string() const { return file.string() + ": " + problem; }

const std::vector<std::string>& StimulusManifest::columns() {
  static const std::vector<std::string> kColumns = {
      "word", "talker", "clip", "audio", "sha256", "duration_s", "frames", "fps",
      "parameter_set", "parameter_set_sha256", "software_version"};
  return kColumns;
}

const std::vector<std::string>& StimulusManifest::timing_columns() {
  static const std::vector<std::string> kColumns = {"timing_set", "timing_talker", "timing_recording_sha256",
                                                    "timing_alignment_sha256"};
  return kColumns;
}

StimulusManifest::StimulusManifest(std::filesystem::path folder) : folder_(std::move(folder)) {}

void StimulusManifest::check_entry(const ManifestEntry& e, const std::string& where) const {
  auto fail = [&](const std::string& problem) { throw InputError(where, problem); };
  if (e.word.empty()) fail("column 'word': empty");
  if (e.talker.empty()) fail("column 'talker': empty");
  if (!is_relative(e.clip))
    fail("column 'clip': '" + e.clip.string() + "' must be a path relative to the set's folder");
  if (!e.audio.empty() && !is_relative(e.audio))
    fail("column 'audio': '" + e.audio.string() + "' must be empty or a path relative to the set's folder");
  if (!is_sha256_hex(e.sha256)) fail("column 'sha256': '" + e.sha256 + "' is not 64 lower-case hex digits");
  if (!e.parameter_set_sha256.empty() && !is_sha256_hex(e.parameter_set_sha256))
    fail("column 'parameter_set_sha256': '" + e.parameter_set_sha256 + "' is not empty or 64 lower-case hex digits");
  if (!(e.duration_s > 0.0) || !std::isfinite(e.duration_s)) fail("column 'duration_s': must be > 0");
  if (e.frames <= 0) fail("column 'frames': must be > 0");
  if (!(e.fps > 0.0) || !std::isfinite(e.fps)) fail("column 'fps': must be > 0");
  const bool any_timing = !e.timing_set.empty() || !e.timing_talker.empty() || !e.timing_recording_sha256.empty() ||
                          !e.timing_alignment_sha256.empty();
  if (!e.head_sha256.empty() && !is_sha256_hex(e.head_sha256))
    fail("column 'head_sha256': '" + e.head_sha256 + "' is not empty or 64 lower-case hex digits");
  if (any_timing) {
    if (e.timing_talker.empty() || e.timing_set.empty())
      fail("columns 'timing_set', 'timing_talker': both must be given for a timed clip, or all timing columns empty");
    if (!is_sha256_hex(e.timing_recording_sha256))
      fail("column 'timing_recording_sha256': '" + e.timing_recording_sha256 + "' is not 64 lower-case hex digits");
    if (!is_sha256_hex(e.timing_alignment_sha256))
      fail("column 'timing_alignment_sha256': '" + e.timing_alignment_sha256 + "' is not 64 lower-case hex digits");
  }
}

StimulusManifest StimulusManifest::load(const std::filesystem::path& path) {
  std::filesystem::path file = path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) file = path / kFileName;
  StimulusManifest m(file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path());
  const std::string text = read_file(file);
  m.sha256_ = sha256_hex(text);
  CsvTable t = parse_csv(text, file.string());
  // The optional columns come in a fixed order: the timing columns, then head_sha256.
  const bool has_head = !t.header.empty() && t.header.back() == "head_sha256";
  std::vector<std::string> with_timing = columns();
  with_timing.insert(with_timing.end(), timing_columns().begin(), timing_columns().end());
  if (has_head) with_timing.push_back("head_sha256");
  const bool has_timing = t.header == with_timing;
  if (!has_timing) {
    std::vector<std::string> plain = columns();
    if (has_head) plain.push_back("head_sha256");
    t.require_exact_header(plain);
  }
  for (const CsvRow& row : t.rows) {
    ManifestEntry e;
    e.word = t.text(row, "word");
    e.talker = t.text(row, "talker");
    e.clip = t.text(row, "clip");
    e.audio = t.text(row, "audio");
    e.sha256 = t.text(row, "sha256");
    e.duration_s = t.number(row, "duration_s");
    e.frames = static_cast<int>(t.integer(row, "frames"));
    e.fps = t.number(row, "fps");
    e.parameter_set = t.text(row, "parameter_set");
    e.parameter_set_sha256 = t.text(row, "parameter_set_sha256");
    e.software_version = t.text(row, "software_version");
    if (has_timing) {
      e.timing_set = t.text(row, "timing_set");
      e.timing_talker = t.text(row, "timing_talker");
      e.timing_recording_sha256 = t.text(row, "timing_recording_sha256");
      e.timing_alignment_sha256 = t.text(row, "timing_alignment_sha256");
    }
    if (has_head) e.head_sha256 = t.text(row, "head_sha256");
    const std::string where = SourceLocation{file.string(), row.line}.to_string();
    m.check_entry(e, where);
    if (m.find(e.word, e.talker))
      throw InputError(SourceLocation{file.string(), row.line},
                       "duplicate row for word '" + e.word + "', talker '" + e.talker + "'");
    m.entries_.push_back(std::move(e));
  }
  return m;
}

void StimulusManifest::add(ManifestEntry entry) {
  check_entry(entry, manifest_path().string() + " (row for '" + entry.word + "', '" + entry.talker + "')");
  for (auto& e : entries_) {
    if (lower(e.word) == lower(entry.word) && e.talker == entry.talker) {
      e = std::move(entry);
      sha256_.clear();
      return;
    }
  }
  entries_.push_back(std::move(entry));
  sha256_.clear();
}

void StimulusManifest::save() const {
  std::vector<const ManifestEntry*> sorted;
  for (const auto& e : entries_) sorted.push_back(&e);
  std::sort(sorted.begin(), sorted.end(), [](const ManifestEntry* a, const ManifestEntry* b) {
    return std::tie(a->talker, a->word) < std::tie(b->talker, b->word);
  });
  // The timing columns only in a set with a timed clip: every other set is written byte for
  // byte as before they existed (its hash, recorded by sessions, does not change).
  const bool timing = std::any_of(entries_.begin(), entries_.end(), [](const ManifestEntry& e) { return e.timed(); });
  std::ostringstream out;
  CsvWriter w(out);
  std::vector<std::string> header = columns();
  if (timing) header.insert(header.end(), timing_columns().begin(), timing_columns().end());
  // Likewise head_sha256 only in a set with a clip of a reshaped talker.
  const bool head = std::any_of(entries_.begin(), entries_.end(), [](const ManifestEntry& e) { return !e.head_sha256.empty(); });
  if (head) header.push_back("head_sha256");
  w.row(header);
  for (const ManifestEntry* e : sorted) {
    std::vector<std::string> fields = {e->word, e->talker, e->clip.generic_string(), e->audio.generic_string(),
                                       e->sha256, format_number(e->duration_s), std::to_string(e->frames),
                                       format_number(e->fps), e->parameter_set, e->parameter_set_sha256,
                                       e->software_version};
    if (timing)
      fields.insert(fields.end(), {e->timing_set.generic_string(), e->timing_talker, e->timing_recording_sha256,
                                   e->timing_alignment_sha256});
    if (head) fields.push_back(e->head_sha256);
    w.row(fields);
  }
  std::filesystem::create_directories(folder_);
  const std::string text = out.str();
  write_file_atomically(manifest_path(), text);
  // The hash of what is now on disk, so sessions can record the exact manifest they used.
  sha256_ = sha256_hex(text);
}

const ManifestEntry* StimulusManifest::find(std::string_view word, std::string_view talker) const {
  const std::string w = lower(word);
  for (const auto& e : entries_)
    if (e.talker == talker && lower(e.word) == w) return &e;
  return nullptr;
}

std::vector<std::string> StimulusManifest::talkers() const {
  std::vector<std::string> names;
  for (const auto& e : entries_) names.push_back(e.talker);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::filesystem::path StimulusManifest::audio_path(const ManifestEntry& e) const {
  return e.audio.empty() ? std::filesystem::path() : folder_ / e.audio;
}

namespace {

std::string row_name(const ManifestEntry& e) { return "row for '" + e.word + "', talker '" + e.talker + "'"; }

// A timed clip: its alignment file must still be the one it was timed with, and the natural
// talker's clip of the word, when one of the sets holds it, must be the recording that timed it.
void verify_timing(std::span<const StimulusManifest> sets, const StimulusManifest& m, const ManifestEntry& e,
                   std::vector<ManifestProblem>& problems) {
  const auto alignment = m.timing_alignment_path(e);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(alignment, ec)) {
    problems.push_back({alignment, "missing (the alignment that timed the " + row_name(e) + ")"});
  } else if (const std::string actual = sha256_file(alignment); actual != e.timing_alignment_sha256) {
    problems.push_back({alignment, "sha256 is " + actual + ", manifest column 'timing_alignment_sha256' says " +
                                       e.timing_alignment_sha256 + " (" + row_name(e) + ")"});
  }
  const auto natural = find_stimulus(sets, e.word, e.timing_talker);
  if (natural && natural->entry->sha256 != e.timing_recording_sha256)
    problems.push_back({m.clip_path(e), "timed from a different recording than the natural talker's clip: column "
                                        "'timing_recording_sha256' is " + e.timing_recording_sha256 + ", but " +
                                        natural->set->manifest_path().string() + " gives '" + e.word + "', talker '" +
                                        e.timing_talker + "' sha256 " + natural->entry->sha256 +
                                        " (the recording changed after the clip was timed from it: rebuild the synthetic set timed from this natural set)"});
}

void verify_entry(const StimulusManifest& m, const ManifestEntry& e, std::vector<ManifestProblem>& problems) {
  const auto clip = m.clip_path(e);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(clip, ec)) {
    problems.push_back({clip, "missing (manifest row for '" + e.word + "', talker '" + e.talker + "')"});
  } else {
    std::string actual;
    try {
      actual = sha256_file(clip);
    } catch (const std::exception& ex) {
      problems.push_back({clip, std::string("unreadable: ") + ex.what()});
    }
    if (!actual.empty() && actual != e.sha256)
      problems.push_back({clip, "sha256 is " + actual + ", manifest says " + e.sha256 +
                                    " (the file was changed after the set was made)"});
  }
  if (!e.audio.empty()) {
    const auto audio = m.audio_path(e);
    if (!std::filesystem::is_regular_file(audio, ec))
      problems.push_back({audio, "missing (audio of '" + e.word + "', talker '" + e.talker + "')"});
  }
}

}  // namespace

std::vector<ManifestProblem> StimulusManifest::verify() const {
  std::vector<ManifestProblem> problems;
  for (const auto& e : entries_) {
    verify_entry(*this, e, problems);
    if (e.timed()) verify_timing(std::span<const StimulusManifest>(this, 1), *this, e, problems);
  }
  return problems;
}

std::vector<ManifestProblem> StimulusManifest::verify(
    std::span<const std::pair<std::string, std::string>> needed) const {
  return verify_stimuli(std::span<const StimulusManifest>(this, 1), needed);
}

std::optional<ResolvedStimulus> find_stimulus(std::span<const StimulusManifest> sets,
                                              std::string_view word, std::string_view talker) {
  for (const auto& set : sets) {
    if (const ManifestEntry* e = set.find(word, talker))
      return ResolvedStimulus{&set, e, set.clip_path(*e), set.audio_path(*e)};
  }
  return std::nullopt;
}

std::vector<ManifestProblem> verify_stimuli(std::span<const StimulusManifest> sets,
                                            std::span<const std::pair<std::string, std::string>> needed) {
  std::vector<ManifestProblem> problems;
  std::vector<const ManifestEntry*> checked;
  for (const auto& [word, talker] : needed) {
    auto found = find_stimulus(sets, word, talker);
    if (!found) {
      std::string where;
      for (const auto& s : sets) where += (where.empty() ? "" : ", ") + s.manifest_path().string();
      problems.push_back({where.empty() ? std::filesystem::path("(no stimulus set given)") : std::filesystem::path(where),
                          "no clip for word '" + word + "', talker '" + talker + "'"});
      continue;
    }
    if (std::find(checked.begin(), checked.end(), found->entry) != checked.end()) continue;
    checked.push_back(found->entry);
    verify_entry(*found->set, *found->entry, problems);
    if (found->entry->timed()) verify_timing(sets, *found->set, *found->entry, problems);
  }
  return problems;
}

}  // namespace vl
