#include "visemelab/analysis/analysis_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "plot_canvas.hpp"
#include "visemelab/analysis/clustering.hpp"
#include "visemelab/analysis/information_transfer.hpp"
#include "visemelab/analysis/plots.hpp"
#include "visemelab/analysis/report_html.hpp"
#include "visemelab/analysis/simulation_note.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/version.hpp"
#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/viseme_map.hpp"

namespace vl {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

std::string file_safe(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  return out;
}

namespace {

std::string num(double v) { return std::isnan(v) ? std::string{} : format_number(v); }
Json json_num(double v) { return std::isnan(v) ? Json(nullptr) : Json(v); }

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string> class_labels(const VisemeMap& map) {
  std::vector<std::string> labels;
  for (const auto& c : map.classes()) labels.push_back(to_string(c.phonemes));
  return labels;
}

/// Everything computed before any file is written.
struct Analysis {
  TrialLog log;
  VisemeMap map;
  std::string lexicon_path, lexicon_sha256;
  ScoredSet set;
  std::size_t reference = 0;
  std::optional<std::size_t> candidate;
  std::vector<std::size_t> display_order;  ///< reference first, then the others alphabetically
  std::vector<TalkerTables> tables;
  Estimates point;
  BootstrapResult boot;
  BootstrapOptions boot_options;
};

Interval ci(const Analysis& a, const std::function<double(const Estimates&)>& f) {
  if (a.boot.replicates.empty()) return {std::nan(""), std::nan(""), 0};
  return percentile_interval(a.boot, f);
}

Json ci_json(const Interval& i) {
  if (std::isnan(i.low) || std::isnan(i.high)) return nullptr;
  return Json::array({i.low, i.high});
}

std::string ci_text(const Interval& i) {
  if (std::isnan(i.low)) return "";
  return "[" + plot::fixed(i.low) + ", " + plot::fixed(i.high) + "]";
}

struct PairIntervals {
  Interval r, ratio, difference;
};

PairIntervals pair_intervals(const Analysis& a, std::size_t t) {
  return {ci(a, [t](const Estimates& e) { return e.versus_reference[t].r; }),
          ci(a, [t](const Estimates& e) { return e.versus_reference[t].ratio; }),
          ci(a, [t](const Estimates& e) { return e.versus_reference[t].difference; })};
}

struct TalkerIntervals {
  Interval viseme, phoneme, word;
  std::vector<Interval> per_class;
};

TalkerIntervals talker_intervals(const Analysis& a, std::size_t t) {
  TalkerIntervals out{ci(a, [t](const Estimates& e) { return e.talkers[t].p_viseme_correct; }),
                      ci(a, [t](const Estimates& e) { return e.talkers[t].p_phoneme_correct; }),
                      ci(a, [t](const Estimates& e) { return e.talkers[t].p_word_correct; }),
                      {}};
  for (std::size_t c = 0; c < a.map.classes().size(); ++c)
    out.per_class.push_back(ci(a, [t, c](const Estimates& e) { return e.talkers[t].p_class_correct[c]; }));
  return out;
}

struct TalkerInformation {
  std::vector<std::pair<std::string, InformationTransfer>> measures;  ///< "visemes", then features
};

TalkerInformation information(const Analysis& a, std::size_t t) {
  TalkerInformation out;
  out.measures.emplace_back("visemes", information_transfer(a.tables[t].visemes));
  const ConfusionMatrix phonemes = phoneme_confusion(a.set, t);
  out.measures.emplace_back("phonemes", information_transfer(phonemes));
  for (Feature f : all_features())
    out.measures.emplace_back(std::string(feature_name(f)), information_transfer(feature_confusion(phonemes, f)));
  return out;
}

std::set<std::string> parameter_sets(const Analysis& a, const std::string& talker) {
  std::set<std::string> out;
  for (const Trial& t : a.log.trials)
    if (!t.practice && t.talker == talker) out.insert(t.parameter_set_sha256);
  return out;
}

std::vector<std::vector<std::string>> confusion_rows(const std::string& talker, const ConfusionMatrix& m,
                                                     const std::vector<std::string>& row_labels,
                                                     const std::vector<std::string>& column_labels) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < m.rows(); ++i)
    for (std::size_t j = 0; j < m.columns(); ++j)
      rows.push_back({talker, row_labels[i], j == m.none_column() ? "none" : column_labels[j], num(m.count(i, j)),
                      num(m.row_total(i)), m.row_total(i) > 0 ? num(m.proportion(i, j)) : ""});
  return rows;
}

Analysis analyse(const AnalysisOptions& o) {
  o.validate();
  Analysis a{load_trials(o.trials), VisemeMap::load(o.visemes.value_or(VisemeMap::default_path())), {}, {}, {}, 0, {},
             {}, {}, {}, {}, o.bootstrap};
  check_poolable(a.log, o.allow_mixed);
  std::optional<Lexicon> own;
  if (o.lexicon) own = Lexicon::load(*o.lexicon);
  const Lexicon& lexicon = own ? *own : Lexicon::bundled();
  a.lexicon_path = lexicon.path().string();
  a.lexicon_sha256 = lexicon.sha256();
  a.set = score_trials(a.log, lexicon, a.map);
  const std::string first = o.trials.front().string();
  if (a.set.talkers.empty()) throw InputError(first, "no test trials (every row is a practice trial)");
  if (a.set.scored.empty())
    throw InputError(first, "none of the " + std::to_string(a.set.unscorable.size()) +
                                " test trials can be scored (first: " + a.set.unscorable.front().reason + ")");
  a.reference = choose_reference(a.set.talkers, o.reference);
  a.candidate = choose_candidate(a.set.talkers, a.reference);
  a.display_order.push_back(a.reference);
  for (std::size_t i = 0; i < a.set.talkers.size(); ++i)
    if (i != a.reference) a.display_order.push_back(i);
  a.tables = tabulate(a.set, a.map);
  a.point = estimate(a.tables, a.reference);
  a.boot = bootstrap(a.set, a.map, a.reference, o.bootstrap);
  return a;
}

std::string resample_description(const BootstrapOptions& b) {
  return b.resample_items ? "participants+words" : "participants";
}

}  // namespace

void AnalysisOptions::validate() const {
  if (trials.empty()) throw OptionError("trials", "no trials CSV given");
  if (bootstrap.replicates < 0)
    throw OptionError("bootstrap.replicates", "must be >= 0 (0: no intervals), got " + std::to_string(bootstrap.replicates));
  if (!(cluster_criterion > 0 && cluster_criterion <= 1))
    throw OptionError("cluster_criterion", "must be in (0, 1], got " + format_number(cluster_criterion));
  if (output.empty()) throw OptionError("output", "no report folder given");
}

namespace {

/// A CSV file of the report: its name in the REPORT folder, header and rows.
struct CsvFile {
  std::string name;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// Everything the REPORT folder holds, computed from the Analysis before any file is written
/// (only report.html is composed at write time: it embeds the PNGs the plots write).
struct Report {
  std::vector<TalkerIntervals> talker_ci;
  std::vector<PairIntervals> pair_ci;
  std::vector<TalkerInformation> info;
  std::vector<std::size_t> unscorable_per_talker;
  std::size_t n_simulated = 0, n_test = 0;
  std::vector<SimulationNote> simulation;  ///< the observers that made simulated inputs
  PairEstimate main_pair{std::nan(""), std::nan(""), std::nan("")};
  std::vector<CsvFile> csvs;  ///< in write order
  CsvFile per_viseme, unscorable, information_transfer;
  Json unscorable_json = Json::array();
  std::vector<std::pair<std::string, VisemeMap>> derived_maps;  ///< file name, map
  std::vector<std::pair<std::string, Clustering>> clusterings;  ///< talker, clustering
  Json derived = Json::object();
  std::vector<BubblePanel> panels;
  BarChart bars;
  Json summary;
};

/// Intervals, information transfer and counts per talker.
void add_estimates(const Analysis& a, Report& r) {
  const auto& talkers = a.set.talkers;
  r.unscorable_per_talker.assign(talkers.size(), 0);
  for (std::size_t t = 0; t < talkers.size(); ++t) {
    r.talker_ci.push_back(talker_intervals(a, t));
    r.pair_ci.push_back(pair_intervals(a, t));
    r.info.push_back(information(a, t));
  }
  for (const auto& u : a.set.unscorable)
    if (auto t = a.set.talker_index(a.log.trials[u.trial].talker)) ++r.unscorable_per_talker[*t];
  for (const Trial& t : a.log.trials)
    if (!t.practice) ++r.n_test, r.n_simulated += t.simulated ? 1 : 0;
  r.simulation = simulation_notes(a.log.inputs);
  if (a.candidate) r.main_pair = a.point.versus_reference[*a.candidate];
}

/// Confusion matrices (viseme and phoneme level) and the per-viseme table.
void add_confusion_tables(const Analysis& a, Report& r) {
  const auto& talkers = a.set.talkers;
  const auto labels = class_labels(a.map);
  std::vector<std::string> consonant_labels;
  for (Phoneme p : consonants()) consonant_labels.emplace_back(arpabet(p));
  const std::vector<std::string> header{"talker", "stimulus", "response", "count", "row_total", "proportion"};
  for (std::size_t t = 0; t < talkers.size(); ++t) {
    r.csvs.push_back({"confusion_" + file_safe(talkers[t]) + ".csv", header,
                      confusion_rows(talkers[t], a.tables[t].visemes, labels, labels)});
    r.csvs.push_back({"confusion_phonemes_" + file_safe(talkers[t]) + ".csv", header,
                      confusion_rows(talkers[t], phoneme_confusion(a.set, t), consonant_labels, consonant_labels)});
  }
  r.per_viseme = {"per_viseme.csv",
                  {"talker", "viseme_class", "phonemes", "n_trials", "n_correct", "p_correct", "ci95_low", "ci95_high"},
                  {}};
  for (std::size_t t : a.display_order)
    for (std::size_t c = 0; c < a.map.classes().size(); ++c) {
      const ConfusionMatrix& m = a.tables[t].visemes;
      r.per_viseme.rows.push_back({talkers[t], a.map.classes()[c].name, labels[c], num(m.row_total(c)),
                                   num(m.count(c, c)), num(a.point.talkers[t].p_class_correct[c]),
                                   num(r.talker_ci[t].per_class[c].low), num(r.talker_ci[t].per_class[c].high)});
    }
  r.csvs.push_back(r.per_viseme);
}

/// Per participant and per word: the same tabulation with a one-hot weight.
void add_rate_tables(const Analysis& a, Report& r) {
  const auto& talkers = a.set.talkers;
  auto rates_row = [](const TalkerTables& tt) {
    return std::vector<std::string>{num(tt.n_trials), num(tt.viseme_correct), num(tt.viseme_correct / tt.n_trials),
                                    num(tt.phoneme_correct / tt.n_trials), num(tt.word_correct / tt.n_trials)};
  };
  const std::vector<std::string> rate_header{"n_trials", "n_viseme_correct", "p_viseme_correct", "p_phoneme_correct",
                                             "p_word_correct"};
  auto with = [&](std::vector<std::string> head) {
    head.insert(head.end(), rate_header.begin(), rate_header.end());
    return head;
  };
  CsvFile per_participant{"per_participant.csv", with({"participant", "group", "talker"}), {}};
  CsvFile per_word{"per_word.csv", with({"word", "talker", "initial_phoneme", "viseme_class"}), {}};
  std::map<std::size_t, std::string> group_of;
  for (const auto& s : a.set.scored) group_of.emplace(s.participant, a.log.trials[s.trial].group);
  for (std::size_t p = 0; p < a.set.participants.size(); ++p) {
    std::vector<double> w(a.set.participants.size(), 0.0);
    w[p] = 1;
    const auto tables = tabulate(a.set, a.map, w);
    for (std::size_t t : a.display_order) {
      if (tables[t].n_trials == 0) continue;
      std::vector<std::string> row{a.set.participants[p], group_of[p], talkers[t]};
      for (auto& v : rates_row(tables[t])) row.push_back(v);
      per_participant.rows.push_back(row);
    }
  }
  std::map<std::size_t, const ScoredTrial*> first_of_word;
  for (const auto& s : a.set.scored) first_of_word.emplace(s.word, &s);
  for (const auto& [word, s] : first_of_word) {
    std::vector<double> w(a.set.words.size(), 0.0);
    w[word] = 1;
    const auto tables = tabulate(a.set, a.map, {}, w);
    for (std::size_t t : a.display_order) {
      if (tables[t].n_trials == 0) continue;
      std::vector<std::string> row{a.set.words[word], talkers[t], std::string(arpabet(s->stimulus_phoneme)),
                                   a.map.classes()[s->stimulus_class].name};
      for (auto& v : rates_row(tables[t])) row.push_back(v);
      per_word.rows.push_back(row);
    }
  }
  r.csvs.push_back(std::move(per_participant));
  r.csvs.push_back(std::move(per_word));
}

/// Unscorable rows and information transfer.
void add_unscorable_and_information(const Analysis& a, Report& r) {
  r.unscorable = {"unscorable.csv", {"source", "line", "participant", "session", "talker", "word", "response", "reason"}, {}};
  for (const auto& u : a.set.unscorable) {
    const Trial& t = a.log.trials[u.trial];
    r.unscorable.rows.push_back(
        {t.source, std::to_string(t.line), t.participant, t.session, t.talker, t.word, t.response, u.reason});
    r.unscorable_json.push_back({{"source", t.source}, {"line", t.line}, {"participant", t.participant},
                                 {"talker", t.talker}, {"word", t.word}, {"response", t.response}, {"reason", u.reason}});
  }
  r.csvs.push_back(r.unscorable);
  r.information_transfer = {"information_transfer.csv",
                            {"talker", "measure", "transmitted_bits", "stimulus_entropy_bits", "relative"}, {}};
  for (std::size_t t : a.display_order)
    for (const auto& [measure, it] : r.info[t].measures)
      r.information_transfer.rows.push_back({a.set.talkers[t], measure, num(it.transmitted_bits),
                                             num(it.stimulus_entropy_bits), num(it.relative)});
  r.csvs.push_back(r.information_transfer);
}

/// Viseme classes from each talker's confusions, and the figures' data.
void add_derived_and_figures(const Analysis& a, const AnalysisOptions& o, Report& r) {
  const auto& talkers = a.set.talkers;
  for (std::size_t t : a.display_order) {
    Clustering c = cluster_visemes(phoneme_confusion(a.set, t), o.cluster_criterion);
    const std::string file = "visemes_from_" + file_safe(talkers[t]) + ".json";
    r.derived_maps.emplace_back(
        file, VisemeMap::from_classes(talkers[t] + "-data",
                                      "visemelab analyze: hierarchical clustering of talker '" + talkers[t] +
                                          "' consonant confusions, criterion " + format_number(o.cluster_criterion) +
                                          " within-class responses (" + software_version() + ")",
                                      c.classes));
    Json classes = Json::array();
    for (std::size_t i = 0; i < c.classes.size(); ++i)
      classes.push_back({{"phonemes", c.classes[i].name}, {"within", json_num(c.within[i])}});
    r.derived[talkers[t]] = {{"path", file}, {"criterion", o.cluster_criterion}, {"classes", classes}};
    r.clusterings.emplace_back(talkers[t], std::move(c));
  }
  for (std::size_t t : a.display_order)
    r.panels.push_back({talkers[t] + (t == a.reference ? " (reference)" : "") + ": " +
                            plot::fixed(a.point.talkers[t].p_viseme_correct) + " correct, n = " +
                            num(a.tables[t].n_trials),
                        a.tables[t].visemes});
  r.bars = {"Viseme accuracy by stimulus class (95% bootstrap intervals)", "proportion viseme-correct",
            class_labels(a.map), {}, 0, 1};
  for (std::size_t t : a.display_order) r.bars.series.push_back({talkers[t], a.point.talkers[t].p_class_correct, {}, {}});
  for (std::size_t s = 0; s < a.display_order.size(); ++s)
    for (const Interval& i : r.talker_ci[a.display_order[s]].per_class) {
      r.bars.series[s].low.push_back(i.low);
      r.bars.series[s].high.push_back(i.high);
    }
}

/// summary.json (docs/formats.md §8).
Json summary_of(const Analysis& a, const AnalysisOptions& o, const Report& r) {
  const auto& talkers = a.set.talkers;
  const PairEstimate& main_pair = r.main_pair;
  const auto& pair_ci = r.pair_ci;
  const auto& talker_ci = r.talker_ci;
  Json summary;
  summary["format"] = "visemelab.analysis-summary.v1";
  summary["reference"] = talkers[a.reference];
  summary["candidate"] = a.candidate ? Json(talkers[*a.candidate]) : Json(nullptr);
  summary["r"] = json_num(main_pair.r);
  summary["ratio"] = json_num(main_pair.ratio);
  summary["difference"] = json_num(main_pair.difference);
  if (a.candidate) {
    const PairIntervals& pc = pair_ci[*a.candidate];
    summary["ci95"] = {{"r", ci_json(pc.r)}, {"ratio", ci_json(pc.ratio)}, {"difference", ci_json(pc.difference)}};
  } else {
    summary["ci95"] = {{"r", nullptr}, {"ratio", nullptr}, {"difference", nullptr}};
  }
  Json talkers_json = Json::object();
  for (std::size_t t : a.display_order) {
    const TalkerEstimate& e = a.point.talkers[t];
    Json it = Json::object();
    for (const auto& [measure, v] : r.info[t].measures)
      it[measure] = {{"transmitted_bits", json_num(v.transmitted_bits)},
                     {"stimulus_entropy_bits", json_num(v.stimulus_entropy_bits)},
                     {"relative", json_num(v.relative)}};
    Json per_class = Json::object();
    for (std::size_t c = 0; c < a.map.classes().size(); ++c)
      per_class[a.map.classes()[c].name] = {{"n_trials", a.tables[t].visemes.row_total(c)},
                                            {"p_correct", json_num(e.p_class_correct[c])},
                                            {"ci95", ci_json(talker_ci[t].per_class[c])}};
    talkers_json[talkers[t]] = {
        {"n_trials", e.n_trials},
        {"n_unscorable", r.unscorable_per_talker[t]},
        {"p_viseme_correct", json_num(e.p_viseme_correct)},
        {"p_phoneme_correct", json_num(e.p_phoneme_correct)},
        {"p_word_correct", json_num(e.p_word_correct)},
        {"ci95",
         {{"p_viseme_correct", ci_json(talker_ci[t].viseme)},
          {"p_phoneme_correct", ci_json(talker_ci[t].phoneme)},
          {"p_word_correct", ci_json(talker_ci[t].word)}}},
        {"parameter_set_sha256", parameter_sets(a, talkers[t])},
        {"per_viseme", per_class},
        {"information_transfer", it}};
  }
  summary["talkers"] = talkers_json;
  Json comparisons = Json::object();
  for (std::size_t t : a.display_order) {
    if (t == a.reference) continue;
    const PairEstimate& p = a.point.versus_reference[t];
    comparisons[talkers[t]] = {{"r", json_num(p.r)}, {"ratio", json_num(p.ratio)}, {"difference", json_num(p.difference)},
                               {"ci95", {{"r", ci_json(pair_ci[t].r)}, {"ratio", ci_json(pair_ci[t].ratio)},
                                         {"difference", ci_json(pair_ci[t].difference)}}}};
  }
  summary["comparisons"] = comparisons;
  Json visemes = Json::object();
  for (const auto& c : a.map.classes()) {
    Json members = Json::array();
    for (Phoneme p : c.phonemes) members.push_back(upper(arpabet(p)));
    visemes[c.name] = members;
  }
  summary["visemes"] = visemes;
  summary["viseme_map"] = {{"name", a.map.name()}, {"path", o.visemes.value_or(VisemeMap::default_path()).string()},
                           {"sha256", a.map.sha256()}};
  summary["lexicon"] = {{"path", a.lexicon_path}, {"sha256", a.lexicon_sha256}};
  summary["simulated"] = r.n_simulated > 0;
  summary["n_simulated_trials"] = r.n_simulated;
  Json simulated_by = Json::array();
  for (const auto& n : r.simulation)
    simulated_by.push_back({{"trials", n.trials.string()}, {"record", n.record.string()}, {"kind", n.kind}, {"summary", n.summary}});
  summary["simulated_by"] = simulated_by;
  summary["n_test_trials"] = r.n_test;
  summary["n_scored"] = a.set.scored.size();
  summary["n_practice_left_out"] = a.set.practice_trials;
  summary["n_unscorable"] = a.set.unscorable.size();
  summary["unscorable"] = r.unscorable_json;
  summary["bootstrap"] = {{"replicates", a.boot_options.replicates},
                          {"seed", a.boot_options.seed},
                          {"resample", resample_description(a.boot_options)},
                          {"interval", "percentile 2.5%-97.5%"},
                          {"rng", "vl::SeededRandom: std::mt19937_64, rejection-sampled indices"}};
  summary["derived_visemes"] = r.derived;
  Json inputs = Json::array();
  for (const auto& in : a.log.inputs) inputs.push_back({{"path", in.path.string()}, {"sha256", in.sha256}});
  summary["inputs"] = inputs;
  summary["software_version"] = software_version();
  return summary;
}

/// report.html's body; reads the PNGs write_report has just written, to embed them.
std::string page_body(const Analysis& a, const AnalysisOptions& o, const Report& r) {
  const auto& talkers = a.set.talkers;
  const auto& talker_ci = r.talker_ci;
  const auto& pair_ci = r.pair_ci;
  const PairEstimate& main_pair = r.main_pair;
  const std::size_t n_simulated = r.n_simulated, n_test = r.n_test;
  std::string body = "<h1>Viseme confusion report</h1>\n";
  if (n_simulated > 0)
    body += "<p class=\"warn\">SIMULATED DATA: " + std::to_string(n_simulated) + " of " + std::to_string(n_test) +
            " test trials come from simulated observers, not people.</p>\n";
  for (const auto& n : r.simulation)
    body += "<p class=\"warn\">Observer of " + html::escape(n.trials.filename().string()) + " (" + html::escape(n.kind) +
            "): " + html::escape(n.summary) + "</p>\n";
  if (n_simulated > 0 && r.simulation.empty())
    body += "<p class=\"warn\">No record says which observer simulated them (TRIALS.observer.json, written by "
            "<code>visemelab simulate</code>, is not beside the trials file).</p>\n";
  body += "<p>Word-initial consonants scored through the lexicon and grouped into the viseme classes of <b>" +
          html::escape(a.map.name()) + "</b>; pooled across sessions and participants. 95% intervals: bootstrap, " +
          std::to_string(a.boot_options.replicates) + " replicates resampling " + resample_description(a.boot_options) +
          ", seed " + std::to_string(a.boot_options.seed) + ".</p>\n<h2>Key numbers</h2>\n";
  html::Table key({"statistic", "value", "95% interval"});
  for (std::size_t t : a.display_order) {
    key.row({"p_viseme_correct, " + talkers[t], plot::fixed(a.point.talkers[t].p_viseme_correct), ci_text(talker_ci[t].viseme)});
  }
  if (a.candidate) {
    const std::string vs = " (" + talkers[*a.candidate] + " vs " + talkers[a.reference] + ")";
    key.row({"difference = reference - candidate" + vs, plot::fixed(main_pair.difference), ci_text(pair_ci[*a.candidate].difference)});
    key.row({"ratio = candidate / reference" + vs, plot::fixed(main_pair.ratio), ci_text(pair_ci[*a.candidate].ratio)});
    key.row({"r between row-proportion matrices" + vs, plot::fixed(main_pair.r), ci_text(pair_ci[*a.candidate].r)});
  }
  body += key.str();
  html::Table rates({"talker", "scored trials", "unscorable", "viseme", "95% CI", "initial phoneme", "95% CI", "word", "95% CI", "parameter set"});
  for (std::size_t t : a.display_order) {
    std::string sets;
    for (const auto& s : parameter_sets(a, talkers[t])) sets += (sets.empty() ? "" : " ") + (s.empty() ? "(video)" : s.substr(0, 12));
    rates.row({talkers[t], num(a.tables[t].n_trials), std::to_string(r.unscorable_per_talker[t]),
               plot::fixed(a.point.talkers[t].p_viseme_correct), ci_text(talker_ci[t].viseme),
               plot::fixed(a.point.talkers[t].p_phoneme_correct), ci_text(talker_ci[t].phoneme),
               plot::fixed(a.point.talkers[t].p_word_correct), ci_text(talker_ci[t].word), sets});
  }
  body += "<h2>Proportion correct per talker</h2>\n" + rates.str();
  body += "<h2>Confusions (seed Figure 2)</h2>\n<p>Rows: stimulus class; columns: response class. Circle area is "
          "proportional to the proportion of responses; the shaded diagonal holds the correct responses.</p>\n" +
          html::image(o.output / "bubbles.png", "bubble plot of viseme confusions") + "\n";
  body += "<h2>Accuracy per viseme class</h2>\n" + html::image(o.output / "per_viseme_accuracy.png", "per-viseme accuracy") + "\n";
  html::Table pv({"talker", "class", "n", "correct", "p", "95% CI"});
  for (const auto& row : r.per_viseme.rows)
    pv.row({row[0], row[2], row[3], row[4], plot::fixed(row[5].empty() ? std::nan("") : std::stod(row[5])),
            row[6].empty() ? "" : "[" + plot::fixed(std::stod(row[6])) + ", " + plot::fixed(std::stod(row[7])) + "]"});
  body += pv.str();
  html::Table itab({"talker", "measure", "transmitted (bits)", "stimulus entropy (bits)", "relative"});
  for (const auto& row : r.information_transfer.rows)
    itab.row({row[0], row[1], plot::fixed(row[2].empty() ? std::nan("") : std::stod(row[2])),
              plot::fixed(row[3].empty() ? std::nan("") : std::stod(row[3])),
              plot::fixed(row[4].empty() ? std::nan("") : std::stod(row[4]))});
  body += "<h2>Information transfer (Miller &amp; Nicely 1955)</h2>\n" + itab.str();
  body += "<h2>Viseme classes from the data (criterion " + plot::fixed(o.cluster_criterion, 2) + ")</h2>\n";
  for (const auto& [talker, c] : r.clusterings) {
    std::string classes;
    for (std::size_t i = 0; i < c.classes.size(); ++i)
      if (c.classes[i].phonemes.size() > 1 || !std::isnan(c.within[i]))
        classes += (classes.empty() ? "" : " | ") + c.classes[i].name;
    body += "<p><b>" + html::escape(talker) + "</b> (visemes_from_" + html::escape(file_safe(talker)) + ".json): " +
            html::escape(classes) + "</p>\n";
  }
  body += "<h2>Unscorable test trials (" + std::to_string(r.unscorable.rows.size()) + ")</h2>\n";
  if (r.unscorable.rows.empty()) {
    body += "<p>None.</p>\n";
  } else {
    html::Table ut({"file", "line", "participant", "session", "talker", "word", "response", "reason"});
    for (const auto& row : r.unscorable.rows) ut.row(row);
    body += ut.str();
  }
  body += "<p>Practice trials left out: " + std::to_string(a.set.practice_trials) + ".</p>\n<h2>Inputs and versions</h2>\n";
  html::Table in({"input", "sha256"});
  for (const auto& i : a.log.inputs) in.row({i.path.string(), i.sha256});
  in.row({"lexicon " + a.lexicon_path, a.lexicon_sha256});
  in.row({"viseme map " + a.map.name(), a.map.sha256()});
  body += in.str() + "<p>visemelab " + html::escape(software_version()) + "</p>\n";
  return body;
}

/// Writes the REPORT folder from what has been computed: CSVs, derived viseme maps, figures,
/// summary.json, and report.html last (it embeds the figures).
void write_report(const Analysis& a, const AnalysisOptions& o, const Report& r) {
  fs::create_directories(o.output);
  for (const CsvFile& f : r.csvs) write_csv(o.output / f.name, f.header, f.rows);
  for (const auto& [file, map] : r.derived_maps) map.save(o.output / file);
  write_bubble_plot(o.output / "bubbles", r.panels, class_labels(a.map));
  write_bar_chart(o.output / "per_viseme_accuracy", r.bars);
  write_file_atomically(o.output / "summary.json", r.summary.dump(2) + "\n");
  write_file_atomically(o.output / "report.html", html::page("Viseme report", page_body(a, o, r)));
}

}  // namespace

AnalysisResult run_analysis(const AnalysisOptions& o) {
  const Analysis a = analyse(o);
  Report report;
  add_estimates(a, report);
  add_confusion_tables(a, report);
  add_rate_tables(a, report);
  add_unscorable_and_information(a, report);
  add_derived_and_figures(a, o, report);
  report.summary = summary_of(a, o, report);
  write_report(a, o, report);

  AnalysisResult result;
  result.report_html = o.output / "report.html";
  result.summary_json = o.output / "summary.json";
  result.reference = a.set.talkers[a.reference];
  if (a.candidate) result.candidate = a.set.talkers[*a.candidate];
  result.n_scored = a.set.scored.size();
  result.n_unscorable = a.set.unscorable.size();
  return result;
}

}  // namespace vl
