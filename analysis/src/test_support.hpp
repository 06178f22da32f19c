// Small controlled inputs for the analysis tests: a temporary directory (vl_test_support) with a tiny lexicon,
// a three-class viseme map and trials CSVs written row by row (hand-computed cases need them).
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "visemelab/test/temp_dir.hpp"
#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/viseme_map.hpp"

namespace vl::test {

/// Words: pat bat mat fat vat sat tat (consonant initials), ant (vowel initial).
inline std::string lexicon_text() {
  return "# test lexicon\n"
         "pat\tp ae t\nbat\tb ae t\nmat\tm ae t\nfat\tf ae t\nvat\tv ae t\n"
         "sat\ts ae t\ntat\tt ae t\nant\tae n t\n";
}

/// Three classes: "p b m", "f v", and every other consonant in "rest".
inline std::string viseme_map_text() {
  return R"({"format": "visemelab.viseme-map.v1", "name": "test3", "source": "test",
 "classes": [{"name": "p b m", "phonemes": ["p", "b", "m"]},
             {"name": "f v", "phonemes": ["f", "v"]},
             {"name": "rest", "phonemes": ["t", "d", "s", "z", "n", "l", "r", "k", "g", "ng", "hh",
                                            "w", "y", "ch", "jh", "sh", "zh", "th", "dh"]}]})";
}

inline const char* kTrialsHeader =
    "participant,group,session,trial_index,practice,word,talker,response,refused_entries,rt_first_key_s,"
    "rt_enter_s,presented_at_utc,stimulus_sha256,parameter_set_sha256,frames_shown,frames_dropped,"
    "software_version,simulated\n";

struct Row {
  std::string participant, word, talker, response;
  bool practice = false;
  std::string parameter_set = "";
  bool simulated = false;
  std::string session = "1";
};

inline std::string trials_csv(const std::vector<Row>& rows) {
  std::string out = kTrialsHeader;
  int i = 0;
  for (const Row& r : rows) {
    std::string pset = r.parameter_set;
    if (pset.empty() && r.talker != "natural") pset = "aaaa";
    out += r.participant + ",A," + r.session + "," + std::to_string(i++) + "," + (r.practice ? "1" : "0") + "," +
           r.word + "," + r.talker + "," + r.response + ",,0.5,1.0,2024-01-01T00:00:00Z,ffff," + pset +
           ",30,0,0.1.0," + (r.simulated ? "1" : "0") + "\n";
  }
  return out;
}

/// The hand-computed case (see scoring_test.cpp for the expected numbers): participant P1 sees
/// both talkers; natural has 7 scored and 3 unscorable test trials plus 1 practice trial.
inline std::vector<Row> hand_case_rows() {
  return {
      {"P1", "pat", "natural", "pat", true},    // practice: left out
      {"P1", "pat", "natural", "bat"},          // viseme correct only
      {"P1", "pat", "natural", "pat"},          // all correct
      {"P1", "fat", "natural", "vat"},          // viseme correct
      {"P1", "fat", "natural", "sat"},          // f v -> rest
      {"P1", "sat", "natural", "tat"},          // viseme correct
      {"P1", "sat", "natural", "ant"},          // vowel-initial response: none
      {"P1", "mat", "natural", "zzz"},          // not in lexicon: none
      {"P1", "mat", "natural", ""},             // unscorable: no response
      {"P1", "ant", "natural", "pat"},          // unscorable: stimulus begins with a vowel
      {"P1", "xyz", "natural", "pat"},          // unscorable: stimulus not in lexicon
      {"P1", "pat", "synthetic", "fat"},
      {"P1", "bat", "synthetic", "bat"},
      {"P1", "fat", "synthetic", "fat"},
      {"P1", "vat", "synthetic", "pat"},
      {"P1", "sat", "synthetic", "sat"},
      {"P1", "tat", "synthetic", "sat"},
  };
}

struct Fixture {
  TempDir dir;
  Lexicon lexicon = Lexicon::load(dir.write("lexicon.tsv", lexicon_text()));
  VisemeMap map = VisemeMap::load(dir.write("map.json", viseme_map_text()));
};

}  // namespace vl::test
