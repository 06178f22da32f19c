#include "visemelab/online/jatos_study.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "visemelab/common/error.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/online/zip_archive.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl::online {
namespace {

using nlohmann::ordered_json;

// A UUID-shaped name from a hash (version-4 layout bits set), so the same inputs give the same
// study UUID and JATOS recognises a re-import as the same study.
std::string uuid_from(const std::string& hex) {
  std::string h = hex.substr(0, 32);
  h[12] = '4';
  h[16] = "89ab"[std::stoi(h.substr(16, 1), nullptr, 16) & 3];
  return h.substr(0, 8) + "-" + h.substr(8, 4) + "-" + h.substr(12, 4) + "-" + h.substr(16, 4) + "-" + h.substr(20, 12);
}

// The web folder's files that go into every archive, and where the npm packages' browser
// builds go (lib/). Nothing is fetched at run time.
struct WebFile {
  std::string source, target;
};
const std::vector<WebFile>& web_files() {
  static const std::vector<WebFile> files{
      {"session.html", "session.html"},
      {"experiment.js", "experiment.js"},
      {"normalise.js", "normalise.js"},
      {"style.css", "style.css"},
      {"node_modules/jspsych/dist/index.browser.min.js", "lib/jspsych.js"},
      {"node_modules/jspsych/css/jspsych.css", "lib/jspsych.css"},
      {"node_modules/@jspsych/plugin-video-keyboard-response/dist/index.browser.min.js", "lib/plugin-video-keyboard-response.js"},
      {"node_modules/@jspsych/plugin-survey-html-form/dist/index.browser.min.js", "lib/plugin-survey-html-form.js"},
  };
  return files;
}

std::string extension_of(const std::filesystem::path& p) {
  const std::string e = p.extension().string();
  return e.empty() ? ".bin" : e;
}

}  // namespace

const std::vector<std::string>& jas_required_fields() {
  static const std::vector<std::string> fields{
      "version", "data.uuid", "data.title", "data.description", "data.dirName", "data.comments", "data.jsonData",
      "data.componentList", "data.componentList[].uuid", "data.componentList[].title",
      "data.componentList[].htmlFilePath", "data.componentList[].reloadable", "data.componentList[].active",
      "data.componentList[].comments", "data.componentList[].jsonData", "data.batchList"};
  return fields;
}

JatosStudySummary write_jatos_study(const JatosStudyOptions& options, const std::filesystem::path& output) {
  const Plan plan = Plan::load(options.plan);
  const std::filesystem::path lexicon_path = options.lexicon.empty() ? data_path("wordlists/lexicon.tsv") : options.lexicon;
  const Lexicon lexicon = Lexicon::load(lexicon_path);
  const std::filesystem::path web = options.web.empty() ? data_path("experiment/online/web") : options.web;

  if (options.stimuli.empty()) throw OptionError("stimuli", "at least one stimulus-set folder is needed");
  std::vector<StimulusManifest> sets;
  for (const auto& dir : options.stimuli) sets.push_back(StimulusManifest::load(dir));

  // Preflight over every trial of every participant: all problems at once, before writing.
  std::vector<std::pair<std::string, std::string>> needed;
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& p : plan.participants())
    for (const auto& t : plan.trials(p))
      if (seen.emplace(t.word, t.talker).second) needed.emplace_back(t.word, t.talker);
  const auto problems = verify_stimuli(sets, needed);
  std::vector<std::string> missing_web;
  for (const auto& f : web_files())
    if (!std::filesystem::is_regular_file(web / f.source)) missing_web.push_back((web / f.source).string());
  if (!problems.empty() || !missing_web.empty()) {
    std::ostringstream msg;
    msg << "the study cannot be exported (" << problems.size() + missing_web.size() << " problem(s)):";
    for (const auto& p : problems) msg << "\n  " << p.to_string();
    for (const auto& m : missing_web) msg << "\n  " << m << ": missing (run scripts/setup.sh, which runs npm ci)";
    throw InputError(options.plan.string(), msg.str());
  }

  // Identity: the plan, the stimulus sets and the lexicon, by hash.
  std::string identity = plan.sha256() + lexicon.sha256();
  for (const auto& s : sets) identity += s.sha256();
  const std::string digest = sha256_hex(identity);
  JatosStudySummary summary;
  summary.uuid = uuid_from(digest);
  summary.dir_name = "visemelab_" + digest.substr(0, 12);
  summary.participants = static_cast<int>(plan.participants().size());
  const std::string dir = summary.dir_name + "/";

  ZipWriter zip(output);
  // Clips are named by their hash, never by their word: the file name must not give the answer.
  std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> clip_names;
  std::set<std::string> written;
  for (const auto& [word, talker] : needed) {
    const auto r = *find_stimulus(sets, word, talker);
    const std::string clip = "clips/" + r.entry->sha256.substr(0, 20) + extension_of(r.clip);
    if (written.insert(clip).second) {
      zip.add_file(dir + clip, r.clip);
      ++summary.clips;
    }
    std::string audio;
    if (!r.audio.empty()) {
      audio = "clips/" + sha256_file(r.audio).substr(0, 20) + extension_of(r.audio);
      if (written.insert(audio).second) zip.add_file(dir + audio, r.audio);
    }
    clip_names[{word, talker}] = {clip, audio};
  }

  ordered_json study;
  study["format"] = kStudyFormat;
  study["study_uuid"] = summary.uuid;
  study["software_version"] = software_version();
  study["plan_sha256"] = plan.sha256();
  study["lexicon_sha256"] = lexicon.sha256();
  study["sessions"] = plan.sessions();
  ordered_json participants = ordered_json::object();
  for (const auto& p : plan.participants()) {
    ordered_json sessions = ordered_json::array();
    for (int s = 1; s <= plan.sessions(); ++s) {
      ordered_json trials = ordered_json::array();
      for (const auto& t : plan.session_trials(p, s)) {
        const auto r = *find_stimulus(sets, t.word, t.talker);
        const auto& [clip, audio] = clip_names.at({t.word, t.talker});
        trials.push_back({{"participant", t.participant}, {"group", t.group}, {"session", t.session},
                          {"trial_index", t.trial_index}, {"practice", t.practice}, {"word", t.word},
                          {"talker", t.talker}, {"clip", clip}, {"audio", audio},
                          {"stimulus_sha256", r.entry->sha256}, {"parameter_set_sha256", r.entry->parameter_set_sha256}});
      }
      sessions.push_back(std::move(trials));
    }
    participants[p] = {{"group", plan.group_of(p)}, {"sessions", std::move(sessions)}};
  }
  study["participants"] = std::move(participants);
  zip.add_bytes(dir + "study.json", study.dump());

  ordered_json lex;
  lex["sha256"] = lexicon.sha256();
  lex["words"] = lexicon.words();
  zip.add_bytes(dir + "lexicon.json", lex.dump());

  for (const auto& f : web_files()) zip.add_file(dir + f.target, web / f.source);

  // The study description JATOS reads (field names as JATOS's own exports spell them).
  ordered_json components = ordered_json::array();
  for (int s = 1; s <= plan.sessions(); ++s) {
    components.push_back({{"uuid", uuid_from(sha256_hex(digest + "session" + std::to_string(s)))},
                          {"title", "Session " + std::to_string(s)},
                          {"htmlFilePath", "session.html"},
                          {"reloadable", true},
                          {"active", true},
                          {"comments", "visemelab session " + std::to_string(s) + " of " + std::to_string(plan.sessions())},
                          {"jsonData", ordered_json{{"session", s}}.dump()}});
  }
  ordered_json batch{{"uuid", uuid_from(sha256_hex(digest + "batch"))},
                     {"title", "Default"},
                     {"active", true},
                     {"maxActiveMembers", nullptr},
                     {"maxTotalMembers", nullptr},
                     {"maxTotalWorkers", nullptr},
                     {"allowedWorkerTypes", {"PersonalMultiple", "PersonalSingle", "Jatos"}},
                     {"comments", nullptr},
                     {"jsonData", nullptr}};
  ordered_json jas;
  jas["version"] = "3";
  jas["data"] = {{"uuid", summary.uuid},
                 {"title", options.title},
                 {"description", "Speechreading: silent clip, typed word, feedback with sound (plan " +
                                     plan.sha256().substr(0, 12) + ", " + software_version() + ")"},
                 {"groupStudy", false},
                 {"linearStudy", true},
                 {"allowPreview", false},
                 {"dirName", summary.dir_name},
                 {"comments", "Study link needs ?participant=<id from the plan>"},
                 {"jsonData", nullptr},
                 {"endRedirectUrl", ""},
                 {"componentList", std::move(components)},
                 {"batchList", ordered_json::array({std::move(batch)})}};
  zip.add_bytes(summary.dir_name + ".jas", jas.dump(2));
  summary.components = plan.sessions();
  zip.commit();
  return summary;
}

}  // namespace vl::online
