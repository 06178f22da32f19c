#include "visemelab/analysis/comparison.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "plot_canvas.hpp"
#include "visemelab/analysis/plots.hpp"
#include "visemelab/analysis/report_html.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/common/version.hpp"

namespace vl {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Estimate {
  double value = kNaN, low = kNaN, high = kNaN;
};

struct ClassAccuracy {
  Estimate p;
  std::string phonemes;
};

struct Experiment {
  fs::path dir;
  std::string label, summary_sha256;
  std::string reference, candidate;
  bool simulated = false;
  Estimate p_reference, p_candidate, difference, ratio, r;
  std::vector<std::string> candidate_sets;
  std::vector<std::string> classes;                               ///< in file order
  std::map<std::string, std::map<std::string, ClassAccuracy>> per_viseme;  ///< talker -> class -> accuracy
};

double number_or_nan(const Json& j) { return j.is_number() ? j.get<double>() : kNaN; }

Estimate estimate_of(const Json& value, const Json& ci) {
  Estimate e{number_or_nan(value), kNaN, kNaN};
  if (ci.is_array() && ci.size() == 2) e.low = number_or_nan(ci[0]), e.high = number_or_nan(ci[1]);
  return e;
}

Experiment load_experiment(const fs::path& dir, const std::string& label) {
  Experiment e;
  e.dir = dir;
  e.label = label;
  const fs::path summary_path = dir / "summary.json";
  if (!fs::exists(summary_path)) throw InputError(summary_path.string(), "not found (is this a `visemelab analyze` report?)");
  Json s;
  try {
    s = Json::parse(read_file(summary_path));
  } catch (const Json::exception& err) {  // parse_error, and out_of_range for numbers beyond double
    throw InputError(summary_path.string(), std::string("not valid JSON: ") + err.what());
  }
  e.summary_sha256 = sha256_file(summary_path);
  auto need = [&](const char* key) -> const Json& {
    if (!s.contains(key)) throw InputError(summary_path.string(), std::string("missing key '") + key + "'");
    return s[key];
  };
  e.reference = need("reference").get<std::string>();
  if (!need("candidate").is_string())
    throw InputError(summary_path.string(), "has no candidate talker (a one-talker report cannot be compared)");
  e.candidate = s["candidate"].get<std::string>();
  e.simulated = need("simulated").get<bool>();
  const Json& talkers = need("talkers");
  for (const std::string& t : {e.reference, e.candidate})
    if (!talkers.contains(t)) throw InputError(summary_path.string(), "talkers." + t + ": missing");
  const Json& ci = need("ci95");
  e.p_reference = estimate_of(talkers[e.reference]["p_viseme_correct"], talkers[e.reference]["ci95"]["p_viseme_correct"]);
  e.p_candidate = estimate_of(talkers[e.candidate]["p_viseme_correct"], talkers[e.candidate]["ci95"]["p_viseme_correct"]);
  e.difference = estimate_of(need("difference"), ci["difference"]);
  e.ratio = estimate_of(need("ratio"), ci["ratio"]);
  e.r = estimate_of(need("r"), ci["r"]);
  if (talkers[e.candidate].contains("parameter_set_sha256"))
    for (const auto& h : talkers[e.candidate]["parameter_set_sha256"]) e.candidate_sets.push_back(h.get<std::string>());
  for (const auto& [name, members] : need("visemes").items()) e.classes.push_back(name);

  const CsvTable pv = read_csv(dir / "per_viseme.csv");
  pv.require_columns({"talker", "viseme_class", "phonemes", "p_correct", "ci95_low", "ci95_high"});
  auto value = [&](const CsvRow& row, const std::string& col) {
    return pv.text(row, col).empty() ? kNaN : pv.number(row, col);
  };
  for (const auto& row : pv.rows)
    e.per_viseme[pv.text(row, "talker")][pv.text(row, "viseme_class")] = {
        {value(row, "p_correct"), value(row, "ci95_low"), value(row, "ci95_high")}, pv.text(row, "phonemes")};
  return e;
}

std::string num(double v) { return std::isnan(v) ? std::string{} : format_number(v); }
std::string ci_text(const Estimate& e) {
  return std::isnan(e.low) ? "" : "[" + plot::fixed(e.low) + ", " + plot::fixed(e.high) + "]";
}
Json json_num(double v) { return std::isnan(v) ? Json(nullptr) : Json(v); }
Json estimate_json(const Estimate& e) {
  return {{"value", json_num(e.value)},
          {"ci95", std::isnan(e.low) ? Json(nullptr) : Json::array({e.low, e.high})}};
}

struct Change {
  std::string from, to, role, talker, viseme_class, phonemes;
  ClassAccuracy before, after;
  double change() const { return after.p.value - before.p.value; }
  std::string direction() const {
    const double c = change();
    if (std::isnan(c)) return "";
    return c > 0 ? "improved" : (c < 0 ? "worse" : "unchanged");
  }
  std::string intervals_overlap() const {
    if (std::isnan(before.p.low) || std::isnan(after.p.low)) return "";
    return before.p.high >= after.p.low && after.p.high >= before.p.low ? "yes" : "no";
  }
};

double lower_bound_of(const std::vector<Experiment>& ex, double floor_value) {
  double lo = floor_value;
  for (const auto& e : ex)
    for (const Estimate* s : {&e.difference, &e.r, &e.ratio, &e.p_candidate})
      for (double v : {s->value, s->low})
        if (!std::isnan(v)) lo = std::min(lo, v);
  return lo;
}

}  // namespace

std::vector<std::string> experiment_labels(const std::vector<fs::path>& reports) {
  auto name = [](const fs::path& p) {
    const fs::path clean = p.lexically_normal();
    return (clean.has_filename() ? clean : clean.parent_path()).filename().string();
  };
  std::map<std::string, int> seen;
  for (const auto& r : reports) ++seen[name(r)];
  std::vector<std::string> labels;
  for (const auto& r : reports) {
    std::string label = name(r);
    if (seen[label] > 1) {
      const fs::path clean = r.lexically_normal();
      const fs::path parent = (clean.has_filename() ? clean : clean.parent_path()).parent_path();
      label = (parent.filename().empty() ? std::string(".") : parent.filename().string()) + "/" + label;
    }
    labels.push_back(label);
  }
  return labels;
}

void ComparisonOptions::validate() const {
  if (reports.empty()) throw OptionError("reports", "no report directories given");
  if (output.empty()) throw OptionError("output", "no comparison folder given");
}

namespace {

/// Per-viseme change between consecutive experiments, for the reference and the candidate role.
std::vector<Change> changes_between(std::vector<Experiment>& ex) {
  std::vector<Change> changes;
  for (std::size_t i = 1; i < ex.size(); ++i)
    for (const std::string role : {"reference", "candidate"}) {
      const std::string& before_talker = role == "reference" ? ex[i - 1].reference : ex[i - 1].candidate;
      const std::string& after_talker = role == "reference" ? ex[i].reference : ex[i].candidate;
      for (const std::string& cls : ex[i].classes) {
        auto b = ex[i - 1].per_viseme[before_talker].find(cls);
        auto a = ex[i].per_viseme[after_talker].find(cls);
        if (b == ex[i - 1].per_viseme[before_talker].end() || a == ex[i].per_viseme[after_talker].end()) continue;
        changes.push_back({ex[i - 1].label, ex[i].label, role,
                           before_talker == after_talker ? after_talker : before_talker + "->" + after_talker, cls,
                           a->second.phonemes, b->second, a->second});
      }
    }

  return changes;
}

const std::vector<std::string> kComparisonHeader{
    "experiment", "report", "reference", "candidate", "p_reference", "p_reference_ci95_low", "p_reference_ci95_high",
    "p_candidate", "p_candidate_ci95_low", "p_candidate_ci95_high", "difference", "difference_ci95_low",
    "difference_ci95_high", "ratio", "ratio_ci95_low", "ratio_ci95_high", "r", "r_ci95_low", "r_ci95_high",
    "candidate_parameter_set_sha256", "simulated"};
const std::vector<std::string> kChangeHeader{"from_experiment", "to_experiment", "role", "talker", "viseme_class", "phonemes",
                                             "p_before", "p_after", "change", "direction", "intervals_overlap"};

/// comparison.csv's rows, one per experiment.
std::vector<std::vector<std::string>> comparison_rows(const std::vector<Experiment>& ex) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : ex) {
      std::vector<std::string> row{e.label, e.dir.string(), e.reference, e.candidate};
      for (const Estimate* s : {&e.p_reference, &e.p_candidate, &e.difference, &e.ratio, &e.r})
        for (double v : {s->value, s->low, s->high}) row.push_back(num(v));
      std::string sets;
      for (const auto& h : e.candidate_sets) sets += (sets.empty() ? "" : "|") + h;
      row.push_back(sets);
      row.push_back(e.simulated ? "1" : "0");
      rows.push_back(std::move(row));
    }
  return rows;
}

/// The line panels of comparison.png: accuracy, difference, ratio and r across experiments.
std::vector<LinePanel> comparison_panels(const std::vector<Experiment>& ex) {
  auto series = [&](const std::string& name, const Estimate Experiment::*member) {
    LineSeries s{name, {}, {}, {}};
    for (const auto& e : ex) {
      s.y.push_back((e.*member).value);
      s.low.push_back((e.*member).low);
      s.high.push_back((e.*member).high);
    }
    return s;
  };
  const double lo = std::floor(lower_bound_of(ex, 0.0) * 10) / 10;
  return {{"Viseme accuracy", "proportion viseme-correct",
                      {series("reference", &Experiment::p_reference), series("candidate", &Experiment::p_candidate)}, 0, 1, {}},
                     {"Difference (reference - candidate)", "difference", {series("difference", &Experiment::difference)},
                      std::min(lo, -0.1), 0.5, 0.0},
                     {"Ratio and r", "value", {series("ratio", &Experiment::ratio), series("r", &Experiment::r)},
                      std::min(lo, 0.5), 1.2, 1.0}};
}

/// The candidate's per-viseme changes as a bar chart (no series: nothing changed or one experiment).
BarChart change_chart(const std::vector<Change>& changes) {
  BarChart bars{"Change in candidate per-viseme accuracy between consecutive experiments", "change in proportion correct",
                {}, {}, -0.1, 0.1};
  std::map<std::string, std::size_t> series_of;
  for (const auto& c : changes) {
    if (c.role != "candidate") continue;
    if (std::find(bars.groups.begin(), bars.groups.end(), c.phonemes) == bars.groups.end()) bars.groups.push_back(c.phonemes);
  }
  for (const auto& c : changes) {
    if (c.role != "candidate") continue;
    const std::string name = c.from + " -> " + c.to;
    if (!series_of.count(name)) {
      series_of[name] = bars.series.size();
      bars.series.push_back({name, std::vector<double>(bars.groups.size(), kNaN), std::vector<double>(bars.groups.size(), kNaN),
                             std::vector<double>(bars.groups.size(), kNaN)});
    }
    const auto g = static_cast<std::size_t>(std::find(bars.groups.begin(), bars.groups.end(), c.phonemes) - bars.groups.begin());
    bars.series[series_of[name]].value[g] = c.change();
    if (std::isnan(c.change())) continue;
    const double extent = std::ceil(std::abs(c.change()) * 20 + 0.5) / 20;  // symmetric, 0.05 steps, some headroom
    bars.y_min = std::min(bars.y_min, -extent);
    bars.y_max = std::max(bars.y_max, extent);
  }
  return bars;
}

/// comparison.json (docs/formats.md §8).
Json comparison_json(const std::vector<Experiment>& ex, const std::vector<Change>& changes) {
  Json j;
  j["format"] = "visemelab.comparison.v1";
  Json exps = Json::array();
  for (const auto& e : ex)
    exps.push_back({{"label", e.label}, {"report", e.dir.string()}, {"summary_sha256", e.summary_sha256},
                    {"reference", e.reference}, {"candidate", e.candidate}, {"simulated", e.simulated},
                    {"p_reference", estimate_json(e.p_reference)}, {"p_candidate", estimate_json(e.p_candidate)},
                    {"difference", estimate_json(e.difference)}, {"ratio", estimate_json(e.ratio)}, {"r", estimate_json(e.r)},
                    {"candidate_parameter_set_sha256", e.candidate_sets}});
  j["experiments"] = exps;
  Json ch = Json::array();
  for (const auto& c : changes)
    ch.push_back({{"from", c.from}, {"to", c.to}, {"role", c.role}, {"talker", c.talker}, {"viseme_class", c.viseme_class},
                  {"p_before", json_num(c.before.p.value)}, {"p_after", json_num(c.after.p.value)},
                  {"change", json_num(c.change())}, {"direction", c.direction()}});
  j["per_viseme_change"] = ch;
  j["software_version"] = software_version();
  return j;
}

/// comparison.html's body; reads the PNGs already written in `out`, to embed them.
std::string comparison_body(const std::vector<Experiment>& ex, const std::vector<Change>& changes, bool have_changes,
                            const fs::path& out) {
  std::string body = "<h1>Successive experiments</h1>\n";
  bool any_simulated = false;
  for (const auto& e : ex) any_simulated = any_simulated || e.simulated;
  if (any_simulated) body += "<p class=\"warn\">SIMULATED DATA in at least one experiment (see the table).</p>\n";
  html::Table t({"experiment", "reference", "p", "95% CI", "candidate", "p", "95% CI", "difference", "95% CI", "ratio",
                 "95% CI", "r", "95% CI", "candidate parameter set", "simulated"});
  for (const auto& e : ex) {
    std::string sets;
    for (const auto& h : e.candidate_sets) sets += (sets.empty() ? "" : " ") + h.substr(0, 12);
    t.row({e.label, e.reference, plot::fixed(e.p_reference.value), ci_text(e.p_reference), e.candidate,
           plot::fixed(e.p_candidate.value), ci_text(e.p_candidate), plot::fixed(e.difference.value), ci_text(e.difference),
           plot::fixed(e.ratio.value), ci_text(e.ratio), plot::fixed(e.r.value), ci_text(e.r), sets, e.simulated ? "yes" : "no"});
  }
  body += t.str() + html::image(out / "comparison.png", "accuracy, difference, ratio and r across experiments") + "\n";
  if (have_changes) {
    body += "<h2>Per-viseme change between consecutive experiments</h2>\n" +
            html::image(out / "per_viseme_change.png", "per-viseme change") + "\n";
    html::Table c({"from", "to", "role", "talker", "class", "before", "after", "change", "direction", "intervals overlap"});
    for (const auto& x : changes)
      c.row({x.from, x.to, x.role, x.talker, x.phonemes, plot::fixed(x.before.p.value), plot::fixed(x.after.p.value),
             plot::fixed(x.change()), x.direction(), x.intervals_overlap()});
    body += c.str();
  }
  html::Table in({"report", "summary.json sha256"});
  for (const auto& e : ex) in.row({e.dir.string(), e.summary_sha256});
  body += "<h2>Inputs</h2>\n" + in.str() + "<p>visemelab " + html::escape(software_version()) + "</p>\n";
  return body;
}

}  // namespace

ComparisonResult run_comparison(const ComparisonOptions& o) {
  o.validate();
  const auto labels = experiment_labels(o.reports);
  std::vector<Experiment> ex;
  for (std::size_t i = 0; i < o.reports.size(); ++i) ex.push_back(load_experiment(o.reports[i], labels[i]));
  // Everything is computed before the first file is written.
  const std::vector<Change> changes = changes_between(ex);
  std::vector<std::vector<std::string>> change_rows;
  for (const auto& c : changes)
    change_rows.push_back({c.from, c.to, c.role, c.talker, c.viseme_class, c.phonemes, num(c.before.p.value),
                           num(c.after.p.value), num(c.change()), c.direction(), c.intervals_overlap()});
  const BarChart bars = change_chart(changes);
  const bool have_changes = !bars.series.empty();
  const Json json = comparison_json(ex, changes);

  fs::create_directories(o.output);
  write_csv(o.output / "comparison.csv", kComparisonHeader, comparison_rows(ex));
  write_csv(o.output / "per_viseme_change.csv", kChangeHeader, change_rows);
  write_line_panels(o.output / "comparison", labels, comparison_panels(ex));
  if (have_changes) write_bar_chart(o.output / "per_viseme_change", bars);
  write_file_atomically(o.output / "comparison.json", json.dump(2) + "\n");
  write_file_atomically(o.output / "comparison.html",
                        html::page("Comparison of experiments", comparison_body(ex, changes, have_changes, o.output)));
  return {o.output / "comparison.html", labels};
}

}  // namespace vl
