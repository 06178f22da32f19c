// A JATOS study archive (.jzip) holding the speechreading experiment in jsPsych 8
// (docs/formats.md §11). JATOS imports a zip with one study description `<dirName>.jas`
// (JSON: version, data{uuid, title, description, dirName, comments, jsonData, endRedirectUrl,
// componentList[...], batchList[...]}) and one assets folder named by its dirName. Here there
// is one component per session of the plan, all running `session.html` with the component's
// jsonData {"session": k}; the participant id comes from the study link (?participant=P03), so
// each participant gets their own group's order from `study.json`.
//
// Before anything is written every clip the plan needs is looked up in the stimulus sets and
// hashed (the runner's preflight, vl::verify_stimuli): one problem and the export is refused,
// with every problem named.
//
//   vl::online::JatosStudyOptions o{.plan = "plan", .stimuli = {"stim/natural", "stim/synthetic"}};
//   auto summary = vl::online::write_jatos_study(o, "study.jzip");
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vl::online {

struct JatosStudyOptions {
  std::filesystem::path plan;                       ///< plan folder (visemelab plan)
  std::vector<std::filesystem::path> stimuli;       ///< stimulus-set folders, searched in order
  std::filesystem::path lexicon;                    ///< empty: the bundled lexicon
  std::filesystem::path web;                        ///< empty: data_path("experiment/online/web")
  std::string title = "visemelab speechreading";
};

struct JatosStudySummary {
  std::string uuid;               ///< the study's JATOS UUID (derived from its inputs' hashes)
  std::string dir_name;           ///< the assets folder
  int components = 0;             ///< one per session
  int clips = 0;                  ///< distinct clip files copied
  int participants = 0;
};

/// The JATOS fields a .jas must have for import, as "data.componentList[].htmlFilePath" paths.
const std::vector<std::string>& jas_required_fields();

/// Writes the archive (atomically). Throws InputError naming every missing or wrongly hashed
/// clip, a bad plan or lexicon, or a web folder without its npm packages (scripts/setup.sh).
JatosStudySummary write_jatos_study(const JatosStudyOptions& options, const std::filesystem::path& output);

/// Format tag of study.json and of every trial record the experiment appends.
inline constexpr const char* kStudyFormat = "visemelab.jatos.study.v1";
inline constexpr const char* kTrialFormat = "visemelab.jatos.trial.v1";

}  // namespace vl::online
