#include "visemelab/wordlists/viseme_map.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_files.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl {
namespace {

using ::testing::HasSubstr;
using wordlists_test::input_error_of;
using wordlists_test::write_temp;

/// A valid map: every consonant in its own little class, in a fixed order.
nlohmann::json valid_map() {
  return nlohmann::json::parse(R"({
    "format": "visemelab.viseme-map.v1", "name": "test", "source": "unit test",
    "classes": [
      {"name": "p b m", "phonemes": ["p", "b", "m"]},
      {"name": "f v", "phonemes": ["f", "v"]},
      {"name": "th dh", "phonemes": ["th", "dh"]},
      {"name": "w r", "phonemes": ["w", "r"]},
      {"name": "sh zh ch jh", "phonemes": ["sh", "zh", "ch", "jh"]},
      {"name": "s z", "phonemes": ["s", "z"]},
      {"name": "l", "phonemes": ["l"]},
      {"name": "t d n", "phonemes": ["t", "d", "n"]},
      {"name": "k g ng hh y", "phonemes": ["k", "g", "ng", "hh", "y"]}
    ]})");
}

std::string load_error(const std::string& name, const nlohmann::json& doc) {
  const auto path = write_temp(name, doc.dump(1));
  return input_error_of([&] { VisemeMap::load(path); });
}

TEST(VisemeMap, LoadsClassesAndLooksUpConsonants) {
  const auto path = write_temp("vm_ok.json", valid_map().dump(2));
  const VisemeMap map = VisemeMap::load(path);
  EXPECT_EQ(map.name(), "test");
  EXPECT_EQ(map.source(), "unit test");
  ASSERT_EQ(map.classes().size(), 9u);
  EXPECT_EQ(map.classes()[4].name, "sh zh ch jh");
  EXPECT_EQ(map.class_of(Phoneme::B), 0u);
  EXPECT_EQ(map.class_of(Phoneme::ZH), 4u);
  EXPECT_EQ(map.class_of(Phoneme::HH), 8u);
  EXPECT_EQ(map.class_of(Phoneme::UW), std::nullopt);
  EXPECT_EQ(map.class_of(Phoneme::SIL), std::nullopt);
  EXPECT_EQ(map.sha256(), sha256_file(path));
}

TEST(VisemeMap, ConsonantInTwoClassesNamesPathAndBothClasses) {
  auto doc = valid_map();
  doc["classes"][7]["phonemes"].push_back("b");
  const std::string msg = load_error("vm_two.json", doc);
  EXPECT_THAT(msg, HasSubstr("vm_two.json: classes[7].phonemes[3]: consonant 'b' is in classes 0 and 7")) << msg;
}

TEST(VisemeMap, MissingConsonantIsNamed) {
  auto doc = valid_map();
  doc["classes"][4]["phonemes"] = {"sh", "ch", "jh"};
  EXPECT_THAT(load_error("vm_missing.json", doc), HasSubstr("classes: consonant 'zh' is in no class"));
}

TEST(VisemeMap, UnknownPhonemeNamesJsonPath) {
  auto doc = valid_map();
  doc["classes"][3]["phonemes"][1] = "xx";
  EXPECT_THAT(load_error("vm_unknown.json", doc), HasSubstr("classes[3].phonemes[1]: unknown phoneme 'xx'"));
  doc["classes"][3]["phonemes"][1] = "R";  // upper case is not the file format
  EXPECT_THAT(load_error("vm_upper.json", doc), HasSubstr("classes[3].phonemes[1]: unknown phoneme 'R'"));
}

TEST(VisemeMap, VowelsAndSilenceHaveNoClass) {
  auto doc = valid_map();
  doc["classes"][0]["phonemes"].push_back("uw");
  EXPECT_THAT(load_error("vm_vowel.json", doc), HasSubstr("classes[0].phonemes[3]: 'uw' is not a consonant"));
  doc = valid_map();
  doc["classes"][0]["phonemes"].push_back("sil");
  EXPECT_THAT(load_error("vm_sil.json", doc), HasSubstr("classes[0].phonemes[3]: 'sil' is not a consonant"));
}

TEST(VisemeMap, StructuralErrorsNameTheirPath) {
  auto doc = valid_map();
  doc["format"] = "visemelab.viseme-map.v0";
  EXPECT_THAT(load_error("vm_format.json", doc), HasSubstr("format: must be \"visemelab.viseme-map.v1\""));
  doc = valid_map();
  doc.erase("source");
  EXPECT_THAT(load_error("vm_source.json", doc), HasSubstr("source: missing"));
  doc = valid_map();
  doc["classes"][2]["phonemes"] = nlohmann::json::array();
  EXPECT_THAT(load_error("vm_empty.json", doc), HasSubstr("classes[2].phonemes: a class needs at least one"));
  doc = valid_map();
  doc["classes"][2]["colour"] = "red";
  EXPECT_THAT(load_error("vm_key.json", doc), HasSubstr("classes[2].colour: unknown key"));
  doc = valid_map();
  doc["classes"][5]["phonemes"][0] = 3;
  EXPECT_THAT(load_error("vm_type.json", doc), HasSubstr("classes[5].phonemes[0]: must be a string"));
  const auto bad = write_temp("vm_syntax.json", "{\"format\": ");
  EXPECT_THAT(input_error_of([&] { VisemeMap::load(bad); }), HasSubstr("vm_syntax.json: malformed JSON"));
  // A number beyond double's range is nlohmann's out_of_range, not parse_error; it escaped as a
  // crash until every JSON exception became an InputError (found by fuzz/marker_points.cpp).
  const auto huge = write_temp("vm_huge.json", "{\"format\": 1" + std::string(400, '6') + "}");
  EXPECT_THAT(input_error_of([&] { VisemeMap::load(huge); }), HasSubstr("vm_huge.json: malformed JSON"));
}

TEST(VisemeMap, FromClassesValidatesAndSaveRoundTrips) {
  const VisemeMap original = VisemeMap::load(write_temp("vm_rt_in.json", valid_map().dump()));
  const VisemeMap built = VisemeMap::from_classes("copy", "built in a test", original.classes());
  const auto out = std::filesystem::path(::testing::TempDir()) / "vm_rt_out.json";
  built.save(out);
  const VisemeMap reloaded = VisemeMap::load(out);
  EXPECT_EQ(reloaded.name(), "copy");
  EXPECT_EQ(reloaded.source(), "built in a test");
  ASSERT_EQ(reloaded.classes().size(), original.classes().size());
  for (Phoneme p : all_phonemes()) EXPECT_EQ(reloaded.class_of(p), original.class_of(p)) << arpabet(p);
  EXPECT_EQ(reloaded.sha256(), built.sha256());

  auto classes = original.classes();
  classes[1].phonemes.push_back(Phoneme::P);
  EXPECT_THAT(input_error_of([&] { VisemeMap::from_classes("bad", "x", classes); }),
              HasSubstr("consonant 'p' is in classes 0 and 1"));
}

}  // namespace
}  // namespace vl
