// vl_online: the JATOS study archive, the import of JATOS's results, and the browser's
// normalisation against the C++ one.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "visemelab/common/paths.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/online/jatos_results.hpp"
#include "visemelab/online/jatos_study.hpp"
#include "visemelab/online/zip_archive.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string> kTest{"bat", "fin", "soup", "well"};
const std::vector<std::string> kPractice{"cat", "nose"};
const std::vector<std::string> kTalkers{"natural", "synthetic"};

// A plan (2 participants, 2 sessions of 1 practice + 4 test trials) and one stimulus set per
// talker whose clips are small files of distinct bytes (the export copies, it does not decode).
struct Study {
  vl::test::TempDir dir{"online"};
  fs::path plan = dir / "plan";
  std::vector<fs::path> stimuli;
  Study() {
    std::string words, practice;
    for (const auto& w : kTest) words += w + "\n";
    for (const auto& w : kPractice) practice += w + "\n";
    vl::PlanOptions o{.words = dir.write("test.txt", words), .practice = dir.write("practice.txt", practice),
                      .talkers = kTalkers, .participants = 2, .seed = 3, .sessions = 2, .practice_per_session = 1};
    vl::make_plan(o).write(plan);
    for (const auto& talker : kTalkers) {
      const fs::path set = dir / ("stim_" + talker);
      vl::StimulusManifest m(set);
      for (const auto& list : {kTest, kPractice})
        for (const auto& w : list) {
          const auto clip = dir.write("stim_" + talker + "/" + w + ".mp4", "clip " + w + " by " + talker);
          vl::ManifestEntry e;
          e.word = w;
          e.talker = talker;
          e.clip = w + ".mp4";
          e.sha256 = vl::sha256_file(clip);
          e.duration_s = 0.8;
          e.frames = 20;
          e.fps = 25.0;
          m.add(e);
        }
      m.save();
      stimuli.push_back(set);
    }
  }
  vl::online::JatosStudyOptions options() const {
    vl::online::JatosStudyOptions o;
    o.plan = plan;
    o.stimuli = stimuli;
    return o;
  }
};

json jas_of(const std::map<std::string, std::string>& entries) {
  for (const auto& [name, bytes] : entries)
    if (name.find('/') == std::string::npos && name.ends_with(".jas")) return json::parse(bytes);
  ADD_FAILURE() << "no .jas at the top";
  return {};
}

// "data.componentList[].uuid" -> present in every element.
bool has_field(const json& j, const std::string& path) {
  const auto dot = path.find('.');
  std::string head = path.substr(0, dot);
  const std::string rest = dot == std::string::npos ? "" : path.substr(dot + 1);
  const bool each = head.ends_with("[]");
  if (each) head.resize(head.size() - 2);
  if (!j.is_object() || !j.contains(head)) return false;
  if (rest.empty()) return true;
  if (!each) return has_field(j[head], rest);
  if (!j[head].is_array() || j[head].empty()) return false;
  for (const auto& e : j[head])
    if (!has_field(e, rest)) return false;
  return true;
}

TEST(JatosStudy, ArchiveHasOneJasAndItsAssetsFolderWithEveryRequiredField) {
  Study s;
  const fs::path out = s.dir / "study.jzip";
  const auto summary = vl::online::write_jatos_study(s.options(), out);
  const auto entries = vl::online::read_zip(out);
  const json jas = jas_of(entries);
  for (const auto& f : vl::online::jas_required_fields()) EXPECT_TRUE(has_field(jas, f)) << f;
  EXPECT_EQ(jas["version"], "3");
  EXPECT_EQ(jas["data"]["uuid"], summary.uuid);
  const std::string dir = jas["data"]["dirName"];
  EXPECT_EQ(dir, summary.dir_name);
  // Everything else lives in the assets folder; the components run its session.html.
  for (const auto& [name, bytes] : entries) {
    if (name != dir + ".jas") {
      EXPECT_TRUE(name.starts_with(dir + "/")) << name;
    }
  }
  ASSERT_EQ(jas["data"]["componentList"].size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const auto& c = jas["data"]["componentList"][k];
    EXPECT_TRUE(entries.count(dir + "/" + c["htmlFilePath"].get<std::string>()));
    EXPECT_EQ(json::parse(c["jsonData"].get<std::string>())["session"], k + 1);
  }
  // jsPsych and its plugins are in the archive, not fetched: no http(s) URL in the page.
  for (const auto* f : {"lib/jspsych.js", "lib/plugin-video-keyboard-response.js", "lib/plugin-survey-html-form.js"})
    EXPECT_TRUE(entries.count(dir + "/" + f)) << f;
  EXPECT_EQ(entries.at(dir + "/session.html").find("http"), std::string::npos);

  // study.json: each participant's sessions in the plan's order, clips named by hash only.
  const vl::Plan plan = vl::Plan::load(s.plan);
  const json study = json::parse(entries.at(dir + "/study.json"));
  for (const auto& p : plan.participants())
    for (int session = 1; session <= 2; ++session) {
      const auto trials = plan.session_trials(p, session);
      const auto& js = study["participants"][p]["sessions"][session - 1];
      ASSERT_EQ(js.size(), trials.size());
      for (std::size_t i = 0; i < trials.size(); ++i) {
        EXPECT_EQ(js[i]["word"], trials[i].word);
        EXPECT_EQ(js[i]["talker"], trials[i].talker);
        EXPECT_EQ(js[i]["trial_index"], trials[i].trial_index);
        EXPECT_EQ(js[i]["practice"], trials[i].practice);
        const std::string clip = js[i]["clip"];
        EXPECT_EQ(clip.find(trials[i].word), std::string::npos) << clip;
        EXPECT_EQ(vl::sha256_hex(entries.at(dir + "/" + clip)), js[i]["stimulus_sha256"]);
      }
    }
  const json lexicon = json::parse(entries.at(dir + "/lexicon.json"));
  EXPECT_EQ(lexicon["words"].size(), vl::Lexicon::bundled().size());
  // The same inputs give the same archive.
  const fs::path again = s.dir / "again.jzip";
  vl::online::write_jatos_study(s.options(), again);
  EXPECT_EQ(vl::sha256_file(out), vl::sha256_file(again));
}

TEST(JatosStudy, MissingAndChangedClipsAreAllNamedAndNothingIsWritten) {
  Study s;
  fs::remove(s.stimuli[0] / "fin.mp4");
  std::ofstream(s.stimuli[1] / "soup.mp4", std::ios::app) << "changed";
  const fs::path out = s.dir / "study.jzip";
  const std::string e = vl::test::error_of([&] { vl::online::write_jatos_study(s.options(), out); });
  EXPECT_NE(e.find("2 problem(s)"), std::string::npos) << e;
  EXPECT_NE(e.find((s.stimuli[0] / "fin.mp4").string() + ": missing"), std::string::npos) << e;
  EXPECT_NE(e.find((s.stimuli[1] / "soup.mp4").string() + ": sha256 is"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(s.dir / "study.jzip.partial"));
}

// The trial records the browser would append for one session, from study.json.
std::vector<json> records_of(const json& study, const std::string& participant, int session) {
  std::vector<json> out;
  for (const auto& t : study["participants"][participant]["sessions"][session - 1]) {
    json r = t;
    r.erase("clip");
    r.erase("audio");
    r["format"] = vl::online::kTrialFormat;
    r["study_uuid"] = study["study_uuid"];
    r["session_trials"] = study["participants"][participant]["sessions"][session - 1].size();
    r["response"] = "bat";
    r["refused_entries"] = json::array({"xqzt"});
    r["rt_first_key_s"] = 0.5;
    r["rt_enter_s"] = 1.25;
    r["presented_at_utc"] = "2026-12-18T01:00:00.000Z";
    r["software_version"] = study["software_version"];
    r["lexicon_sha256"] = study["lexicon_sha256"];
    r["browser_clip_end_ms"] = 1000 * out.size() + 800;
    r["browser_accepted_ms"] = 1000 * out.size() + 950;
    r["browser_user_agent"] = "Test, with a comma";
    out.push_back(r);
  }
  return out;
}

fs::path results_zip(const fs::path& path, const std::string& uuid, const std::vector<std::vector<json>>& components) {
  vl::online::ZipWriter z(path);
  z.add_bytes("metadata.json", json{{"apiVersion", "1.0.1"}, {"data", json::array({{{"studyUuid", uuid}}})}}.dump());
  for (std::size_t c = 0; c < components.size(); ++c) {
    std::string text;
    for (const auto& r : components[c]) text += r.dump() + "\n";
    z.add_bytes("study_result_1/comp_result_" + std::to_string(c + 1) + "/data.txt", text);
  }
  z.commit();
  return path;
}

struct Exported {
  Study s;
  json study;
  std::string uuid;
  Exported() {
    const fs::path out = s.dir / "study.jzip";
    uuid = vl::online::write_jatos_study(s.options(), out).uuid;
    const auto entries = vl::online::read_zip(out);
    study = json::parse(entries.at(jas_of(entries)["data"]["dirName"].get<std::string>() + "/study.json"));
  }
};

TEST(JatosResults, ImportGivesThePlanTrialsWithTheirResponses) {
  Exported e;
  const auto zip = results_zip(e.s.dir / "results.zip", e.uuid, {records_of(e.study, "P01", 1), records_of(e.study, "P02", 2)});
  EXPECT_EQ(vl::online::study_uuid_of(e.s.dir / "study.jzip"), e.uuid);
  const auto r = vl::online::import_jatos_results(zip, e.uuid);
  const vl::Plan plan = vl::Plan::load(e.s.plan);
  auto expected = plan.session_trials("P01", 1);
  for (const auto& t : plan.session_trials("P02", 2)) expected.push_back(t);
  ASSERT_EQ(r.rows.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(r.rows[i].plan, expected[i]);
    ASSERT_TRUE(r.rows[i].response);
    EXPECT_EQ(r.rows[i].response->response, "bat");
    EXPECT_EQ(r.rows[i].response->refused_entries, std::vector<std::string>{"xqzt"});
    EXPECT_EQ(r.rows[i].response->rt_enter_s, 1.25);
  }
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(r.browser.size(), expected.size());
  EXPECT_EQ(r.browser[2].trial_index, expected[2].trial_index);
  EXPECT_EQ(r.browser[2].accepted_ms, 2950.0);
  vl::online::write_browser_timing_csv(e.s.dir / "browser.csv", r.browser);
  std::ifstream f(e.s.dir / "browser.csv");
  std::string header, first;
  std::getline(f, header);
  std::getline(f, first);
  EXPECT_EQ(header, "participant,session,trial_index,browser_clip_end_ms,browser_accepted_ms,browser_user_agent");
  EXPECT_EQ(first, "P01,1,1,800,950,\"Test, with a comma\"");
}

TEST(JatosResults, AnotherStudyADoubledAndAMissingTrialAreNamed) {
  Exported e;
  const auto records = records_of(e.study, "P01", 1);
  // Another study (by metadata.json, and by the records against the expected UUID).
  const auto other = results_zip(e.s.dir / "other.zip", "00000000-0000-4000-8000-000000000000", {records});
  EXPECT_NE(vl::test::error_of([&] { vl::online::import_jatos_results(other, e.uuid); }).find("results of another study"),
            std::string::npos);
  auto foreign = records;
  foreign[2]["study_uuid"] = "00000000-0000-4000-8000-000000000000";
  const auto mixed = results_zip(e.s.dir / "mixed.zip", e.uuid, {foreign});
  EXPECT_EQ(vl::test::error_of([&] { vl::online::import_jatos_results(mixed, ""); }),
            (e.s.dir / "mixed.zip").string() + ":study_result_1/comp_result_1/data.txt:3: a trial of another study: study_uuid "
            "00000000-0000-4000-8000-000000000000, expected " + e.uuid);
  auto doubled = records;
  doubled.insert(doubled.begin() + 3, records[2]);
  const auto twice = results_zip(e.s.dir / "twice.zip", e.uuid, {doubled});
  const std::string d = vl::test::error_of([&] { vl::online::import_jatos_results(twice, e.uuid); });
  EXPECT_NE(d.find("P01 session 1 trial 3 recorded twice (" + (e.s.dir / "twice.zip").string() +
                   ":study_result_1/comp_result_1/data.txt:3 and "),
            std::string::npos)
      << d;
  auto gap = records;
  gap.erase(gap.begin() + 1);
  const auto missing = results_zip(e.s.dir / "missing.zip", e.uuid, {gap});
  EXPECT_EQ(vl::test::error_of([&] { vl::online::import_jatos_results(missing, e.uuid); }),
            (e.s.dir / "missing.zip").string() + ": 1 problem(s):\n  P01 session 1 trial 2 missing");
  // A session cut short at the end is kept, with a warning.
  auto cut = records;
  cut.pop_back();
  const auto r = vl::online::import_jatos_results(results_zip(e.s.dir / "cut.zip", e.uuid, {cut}), e.uuid);
  EXPECT_EQ(r.rows.size(), cut.size());
  EXPECT_EQ(r.warnings, std::vector<std::string>{"P01 session 1 incomplete: 4 of 5 trials answered"});
}

// The browser's normalise.js (run by node) and vl::Lexicon::normalise agree on tricky entries.
TEST(Normalise, BrowserAgreesWithCpp) {
  const std::vector<std::string> inputs{
      "bat", "BAT", "  Bat\t", "\r\nfin\n", " Don\u2019t ", "\u2018tis", "don't", "\u00a0bat", "bat\u00a0",
      "\u00c9cole", "STRA\u00dfE", "i\u0307", "  ", "", "b a t", "O'CLOCK", "rock\u2019n\u2019roll", "\u201cbat\u201d",
      "\tWELL ", "\u0130stanbul", "\uff42at"};
  vl::test::TempDir dir("normalise");
  const auto in = dir.write("in.json", json(inputs).dump());
  const fs::path out = dir / "out.json";
  const fs::path script = vl::data_path("experiment/online/web/test/normalise_cli.js");
  const auto r = vl::test::run_command("node '" + script.string() + "' '" + in.string() + "' '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream f(out);
  const auto got = json::parse(f).get<std::vector<std::string>>();
  ASSERT_EQ(got.size(), inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) EXPECT_EQ(got[i], vl::Lexicon::normalise(inputs[i])) << "input #" << i;
}

}  // namespace
