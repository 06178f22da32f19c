// Simulated participants: valid lexicon words from the drawn class, accuracy that approaches the
// observer's probabilities, determinism, and the observer file's validation.
#include "visemelab/experiment/simulate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <numeric>

#include "test_fixtures.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/wordlists/word_list.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/experiment/trials_csv.hpp"

namespace vl {
namespace {

struct SimulateFixture : ::testing::Test {
  test::ScratchDir dir{"simulate"};
  VisemeMap map = test::test_viseme_map();
  std::vector<std::string> lexicon_words;
  std::optional<Lexicon> lexicon;
  std::optional<Plan> plan;

  void SetUp() override {
    lexicon_words = test::write_test_lexicon(dir / "lexicon.tsv");
    lexicon = Lexicon::load(dir / "lexicon.tsv");
    map.save(dir / "map.json");
    // Test words: every 3rd lexicon word (264 of them), practice: 20 others.
    std::vector<std::string> words, practice;
    for (std::size_t i = 0; i < lexicon_words.size(); ++i) {
      if (i % 3 == 0 && words.size() < 264) words.push_back(lexicon_words[i]);
      else if (i % 3 == 1 && practice.size() < 20) practice.push_back(lexicon_words[i]);
    }
    PlanOptions o;
    o.words = test::write_word_list(dir / "test.txt", words);
    o.practice = test::write_word_list(dir / "practice.txt", practice);
    o.talkers = {"natural", "synthetic"};
    o.participants = 12;
    o.seed = 7;
    plan = make_plan(o);
    plan->write(dir / "plan");
  }
  ObserverModel observer(const std::string& json) {
    test::write_text(dir / "observer.json", json);
    return ObserverModel::load(dir / "observer.json", map);
  }
};

// natural: 0.7 correct everywhere; synthetic: an explicit row for "p b m" and "f v", else 0.6.
const char* kObserver = R"({
  "format": "visemelab.observer.v1", "viseme_map": "test8",
  "talkers": {
    "natural": {"default_accuracy": 0.7},
    "synthetic": {"default_accuracy": 0.6, "confusions": {
      "p b m": {"p b m": 0.5, "f v": 0.3, "vowel": 0.2},
      "f v": {"f v": 0.9, "p b m": 0.1}}}}})";

TEST_F(SimulateFixture, ResponsesAreLexiconWordsOfTheDrawnClass) {
  // A deterministic observer: every stimulus class is answered with class "th dh".
  std::vector<std::string> names;
  for (const auto& c : map.classes()) names.push_back(c.name);
  names.push_back(ObserverModel::kVowelClass);
  std::string rows;
  for (const auto& c : names) rows += (rows.empty() ? "" : ",") + ("\"" + c + "\": {\"th dh\": 1}");
  const ObserverModel th = observer(std::string(R"({"format": "visemelab.observer.v1", "talkers": {"natural": {"confusions": {)") +
                                    rows + "}}, \"synthetic\": {\"confusions\": {" + rows + "}}}}");
  const auto out = simulate_trials(*plan, {"P01", "P02"}, th, *lexicon, {.seed = 3});
  ASSERT_EQ(out.size(), 2u * 4 * 137);
  const std::size_t th_class = 2;
  ASSERT_EQ(th.class_names()[th_class], "th dh");
  std::map<std::string, int> distinct;
  for (const auto& r : out) {
    ASSERT_TRUE(r.response);
    EXPECT_TRUE(r.response->simulated);
    EXPECT_TRUE(lexicon->contains(r.response->response)) << r.response->response;
    EXPECT_EQ(initial_class(r.response->response, *lexicon, th), th_class) << r.response->response;
    ++distinct[r.response->response];
  }
  // 2 consonants x 15 vowels x 3 finals = 90 "th dh" words, drawn uniformly: most of them appear.
  EXPECT_GT(distinct.size(), 80u);
}

// A number beyond double's range is nlohmann's out_of_range, not parse_error; it escaped the
// reader as a crash (the same bug as fuzz/marker_points.cpp found in the marker reader).
TEST_F(SimulateFixture, ObserverWithANumberBeyondDoubleIsAnInputError) {
  try {
    observer(R"({"format": "visemelab.observer.v1", "talkers": {"natural": {"default_accuracy": 1)" +
             std::string(400, '0') + "}}}");
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("observer.json: not valid JSON"), std::string::npos) << e.what();
  }
}

// A "format" that is not a string was a JSON type_error out of the reader (found by fuzzing
// the marker reader, which had the same test).
TEST_F(SimulateFixture, ObserverWithAFormatThatIsNotAStringIsAnInputError) {
  try {
    observer(R"({"format": {"x": 1}})");
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("observer.json: format: expected 'visemelab.observer.v1'"), std::string::npos)
        << e.what();
  }
}

TEST_F(SimulateFixture, EmpiricalAccuracyApproachesTheObserver) {
  const ObserverModel obs = observer(kObserver);
  const auto out = simulate_trials(*plan, plan->participants(), obs, *lexicon, {.seed = 11});
  ASSERT_EQ(out.size(), 12u * 4 * 137);
  // Per talker and stimulus class: response-class frequencies.
  std::map<std::string, std::vector<std::vector<int>>> counts;
  std::map<std::string, std::vector<int>> class_counts;
  for (const auto& t : {"natural", "synthetic"}) {
    counts[t].assign(obs.class_count(), std::vector<int>(obs.class_count(), 0));
    class_counts[t].assign(obs.class_count(), 0);
  }
  for (const auto& r : out) {
    if (r.plan.practice) continue;
    const std::size_t s = initial_class(r.plan.word, *lexicon, obs);
    ++counts[r.plan.talker][s][initial_class(r.response->response, *lexicon, obs)];
    ++class_counts[r.plan.talker][s];
  }
  for (const auto& t : {"natural", "synthetic"}) {
    int correct = 0, total = 0;
    for (std::size_t s = 0; s < obs.class_count(); ++s) {
      correct += counts[t][s][s];
      total += class_counts[t][s];
      for (std::size_t k = 0; k < obs.class_count(); ++k) {
        const int n = class_counts[t][s];
        if (n < 200) continue;
        const double p = obs.probability(t, s, k);
        const double tolerance = 4.5 * std::sqrt(p * (1 - p) / n) + 1e-9;  // 4.5 sigma
        EXPECT_NEAR(static_cast<double>(counts[t][s][k]) / n, p, tolerance) << t << " " << s << "->" << k << " n=" << n;
      }
    }
    EXPECT_EQ(total, 12 * 264);
    // class_accuracy (the summary `visemelab simulate` prints) counts the same trials.
    const auto summary = class_accuracy(out, *lexicon, obs.viseme_map());
    ASSERT_EQ(summary.size(), 2u);
    const ClassAccuracy& mine = summary[std::string(t) == "natural" ? 0 : 1];
    EXPECT_EQ(mine.talker, t);
    EXPECT_EQ(mine.correct, static_cast<std::size_t>(correct));
    EXPECT_EQ(mine.total, static_cast<std::size_t>(total));
    const double expected = obs.expected_accuracy(t, class_counts[t]);
    EXPECT_NEAR(static_cast<double>(correct) / total, expected, 0.03) << t;
  }
  // The explicit synthetic row: "p b m" -> "f v" about 0.3, never "s z".
  const auto& pbm = counts["synthetic"][0];
  EXPECT_EQ(pbm[5], 0);
  EXPECT_GT(pbm[1], 0);
}

TEST_F(SimulateFixture, SeededPerParticipantAndWrittenAsSimulatedRows) {
  const ObserverModel obs = observer(kObserver);
  const auto all = simulate_trials(*plan, plan->participants(), obs, *lexicon, {.seed = 5});
  const auto p03 = simulate_trials(*plan, {"P03"}, obs, *lexicon, {.seed = 5});
  const auto other = simulate_trials(*plan, {"P03"}, obs, *lexicon, {.seed = 6});
  ASSERT_EQ(p03.size(), 548u);
  std::vector<StoredTrial> p03_in_all;
  for (const auto& r : all)
    if (r.plan.participant == "P03") p03_in_all.push_back(r);
  EXPECT_EQ(trials_csv_text(p03), trials_csv_text(p03_in_all));
  EXPECT_NE(trials_csv_text(p03), trials_csv_text(other));

  // The summary the CLI prints: rows, distinct participants, class accuracy per talker.
  const SimulationSummary one = summarize_simulation(p03, *lexicon, obs.viseme_map());
  EXPECT_EQ(one.trials, 548u);
  EXPECT_EQ(one.participants, 1u);
  const SimulationSummary every = summarize_simulation(all, *lexicon, obs.viseme_map());
  EXPECT_EQ(every.trials, all.size());
  EXPECT_EQ(every.participants, plan->participants().size());
  ASSERT_EQ(every.accuracy.size(), 2u);
  const auto accuracy = class_accuracy(all, *lexicon, obs.viseme_map());
  EXPECT_EQ(every.accuracy[0].talker, "natural");
  EXPECT_EQ(every.accuracy[1].correct, accuracy[1].correct);
  EXPECT_EQ(every.accuracy[1].total, accuracy[1].total);
  // Both proportions are strictly between 0 and 1 here, so each prints as "0.ddd...".
  const std::string text = one.text();
  EXPECT_EQ(text.rfind("548 simulated trials of 1 participant(s); class accuracy natural 0.", 0), 0u) << text;
  EXPECT_NE(text.find(" synthetic 0."), std::string::npos) << text;

  // Written as simulated rows under the pinned header (the CLI's run: tests/src/experiment_cli_test.cpp).
  write_trials_csv(dir / "sim.csv", p03);
  const std::string csv = read_file(dir / "sim.csv");
  EXPECT_EQ(csv, trials_csv_text(p03));
  const auto back = read_trials_csv(dir / "sim.csv");
  for (const auto& r : back) {
    EXPECT_TRUE(r.response && r.response->simulated);
    EXPECT_FALSE(r.response && r.response->presentation) << "no runner: presentation columns empty";
    EXPECT_EQ(r.lexicon_sha256, lexicon->sha256());  // --lexicon is recorded in every row
  }
  std::string header;
  for (const auto& c : trials_csv_columns()) header += (header.empty() ? "" : ",") + c;
  EXPECT_EQ(csv.substr(0, csv.find('\n')), header);
  const std::string row1 = csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n') - 1);
  // simulated = 1, then no presentation, then the lexicon's SHA-256
  EXPECT_EQ(row1.substr(row1.size() - 73), ",1,,,,,,," + lexicon->sha256()) << row1;
}

TEST_F(SimulateFixture, ObserverFilesAreValidatedWithJsonPaths) {
  auto message = [&](const std::string& json) {
    try {
      observer(json);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"format": "visemelab.observer.v1", "talkers": {"natural": {"confusions":
      {"p b m": {"p b m": 0.5, "f v": 0.4}}, "default_accuracy": 0.5}}})")
                .find("talkers.natural.confusions.p b m: row sums to 0.9"),
            std::string::npos);
  EXPECT_NE(message(R"({"format": "visemelab.observer.v1", "talkers": {"natural": {"confusions":
      {"p b m": {"k": 1}}, "default_accuracy": 0.5}}})")
                .find("talkers.natural.confusions.p b m.k: unknown class 'k'"),
            std::string::npos);
  EXPECT_NE(message(R"({"format": "visemelab.observer.v1", "talkers": {"natural": {}}})")
                .find("no row for stimulus class 'p b m' and no default_accuracy"),
            std::string::npos);
  EXPECT_NE(message(R"({"format": "visemelab.observer.v1", "viseme_map": "walden1977", "talkers": {"natural": {"default_accuracy": 1}}})")
                .find("viseme_map"),
            std::string::npos);
  // A talker of the plan that the observer does not know.
  const ObserverModel only_natural = observer(R"({"format": "visemelab.observer.v1", "talkers": {"natural": {"default_accuracy": 1}}})");
  EXPECT_THROW(simulate_trials(*plan, {"P01"}, only_natural, *lexicon), InputError);
}

// The shipped example observer: valid for the default map, and on the bundled test list its
// expected figures are the seed's (natural .689, synthetic .652, ratio .946, r = .927 between
// the two matrices over the 9 x 9 class cells, as `analyze` computes it; synthetic /r/ mostly
// answered /f v/), baseline/revised for the demo. data/observers/README.md: the derivation.
TEST(ExampleObserver, MatchesTheSeedFiguresOnTheBundledTestList) {
  const VisemeMap map = VisemeMap::load(VisemeMap::default_path());
  const ObserverModel obs = ObserverModel::load(data_path("data/observers/example.json"), map);
  const Lexicon& lex = Lexicon::bundled();
  std::vector<int> counts(obs.class_count(), 0);
  for (const auto& w : load_word_list(data_path("wordlists/test_words.txt"))) ++counts[initial_class(w, lex, obs)];
  const double natural = obs.expected_accuracy("natural", counts), synthetic = obs.expected_accuracy("synthetic", counts);
  EXPECT_NEAR(natural, 0.689, 0.002);
  EXPECT_NEAR(synthetic, 0.652, 0.002);
  EXPECT_NEAR(synthetic / natural, 0.946, 0.002);
  EXPECT_NEAR(obs.expected_accuracy("baseline", counts), 0.652, 0.002);
  EXPECT_GT(obs.expected_accuracy("revised", counts), obs.expected_accuracy("baseline", counts));
  EXPECT_LT(obs.expected_accuracy("revised", counts), natural);

  // Pearson's r over the cells of the consonant classes (the vowel class has no stimuli).
  const std::size_t k = map.classes().size();
  std::vector<double> x, y;
  for (std::size_t s = 0; s < k; ++s)
    for (std::size_t r = 0; r < k; ++r) {
      x.push_back(obs.probability("natural", s, r));
      y.push_back(obs.probability("synthetic", s, r));
    }
  const auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); };
  const double mx = mean(x), my = mean(y);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  EXPECT_NEAR(sxy / std::sqrt(sxx * syy), 0.927, 0.002);

  // The stated confusion: synthetic /r/ -> /f v/ is its /r/ row's largest error; natural's is small.
  std::size_t r_class = k, fv_class = k;
  for (std::size_t c = 0; c < k; ++c) {
    if (map.classes()[c].name == "r") r_class = c;
    if (map.classes()[c].name == "f v") fv_class = c;
  }
  ASSERT_LT(r_class, k);
  ASSERT_LT(fv_class, k);
  EXPECT_GT(obs.probability("synthetic", r_class, fv_class), 0.4);
  EXPECT_LT(obs.probability("natural", r_class, fv_class), 0.01);
  for (std::size_t c = 0; c < k; ++c)
    if (c != r_class && c != fv_class) {
      EXPECT_GT(obs.probability("synthetic", r_class, fv_class), obs.probability("synthetic", r_class, c));
    }
}

}  // namespace
}  // namespace vl
