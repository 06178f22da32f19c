#include "visemelab/synthesis/parameter_set.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/synthesis/head_parameters.hpp"

namespace vl {
namespace {

using json = nlohmann::ordered_json;

json minimal() {
  return json::parse(R"({
    "format": "visemelab.parameter-set.v1", "name": "t", "description": "",
    "parameters": {"jaw_rotation": {"min": 0, "max": 25, "neutral": 2, "unit": "deg"},
                   "lip_protrusion": {"min": 0, "max": 10, "neutral": 0, "unit": "mm"}},
    "defaults": {"alpha": 1.0, "theta_anticipatory": 12.0, "theta_carryover": 12.0, "c": 1.0, "peak_offset_s": 0.0},
    "segments": {"uw": {"lip_protrusion": {"target": 0.9, "alpha": 4.0, "theta_anticipatory": 8.0}}}
  })");
}

std::string error_of(const json& doc) {
  try {
    ParameterSet::from_json(doc, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterSet, ResolvesListedAndDefaultedPairs) {
  ParameterSet set = ParameterSet::from_json(minimal(), "p.json");
  ASSERT_EQ(set.parameter_count(), 2u);
  EXPECT_EQ(set.parameters()[0].name, "jaw_rotation");  // file order kept
  const auto k = *set.index_of("lip_protrusion");
  const Definition& uw = set.definition(Phoneme::UW, k);
  EXPECT_DOUBLE_EQ(uw.target, 0.9);
  EXPECT_DOUBLE_EQ(uw.alpha, 4.0);
  EXPECT_DOUBLE_EQ(uw.theta_anticipatory, 8.0);
  EXPECT_DOUBLE_EQ(uw.theta_carryover, 12.0);  // missing field from defaults
  const Definition& s_jaw = set.definition(Phoneme::S, 0);
  EXPECT_DOUBLE_EQ(s_jaw.target, 2.0);  // unlisted pair: neutral
  EXPECT_TRUE(set.is_listed(Phoneme::UW, k));
  EXPECT_FALSE(set.is_listed(Phoneme::S, k));
}

TEST(ParameterSet, MessagesNameTheJsonPath) {
  json d = minimal();
  d["segments"]["uw"]["lip_protrusion"]["alpha"] = 0;
  EXPECT_EQ(error_of(d), "p.json: segments.uw.lip_protrusion.alpha: must be > 0");
  d = minimal();
  d["segments"]["xx"] = json::object();
  EXPECT_NE(error_of(d).find("segments.xx: unknown phoneme 'xx'"), std::string::npos);
  d = minimal();
  d["segments"]["uw"]["nose_wiggle"] = json::object();
  EXPECT_NE(error_of(d).find("segments.uw.nose_wiggle: unknown parameter"), std::string::npos);
  d = minimal();
  d["segments"]["uw"]["lip_protrusion"]["target"] = 11;
  EXPECT_NE(error_of(d).find("segments.uw.lip_protrusion.target: target 11"), std::string::npos);
  d = minimal();
  d["parameters"]["jaw_rotation"]["min"] = 30;
  EXPECT_NE(error_of(d).find("parameters.jaw_rotation: min must be < max"), std::string::npos);
  d = minimal();
  d["segments"]["uw"]["lip_protrusion"]["c"] = "x";
  EXPECT_NE(error_of(d).find("segments.uw.lip_protrusion.c: must be a number"), std::string::npos);
  d = minimal();
  d["format"] = "other";
  EXPECT_NE(error_of(d).find("format: must be"), std::string::npos);
}

TEST(ParameterSet, UnitsMustBeTheOnesTheHeadReads) {
  json d = minimal();
  d["parameters"]["jaw_rotation"]["unit"] = "rad";
  EXPECT_EQ(error_of(d), "p.json: parameters.jaw_rotation.unit: \"rad\" but the head expects \"deg\"");
  d = minimal();
  d["parameters"]["lip_protrusion"]["unit"] = "cm";
  EXPECT_EQ(error_of(d), "p.json: parameters.lip_protrusion.unit: \"cm\" but the head expects \"mm\"");
  d = minimal();
  d["parameters"]["lip_protrusion"].erase("unit");
  EXPECT_EQ(error_of(d), "p.json: parameters.lip_protrusion.unit: missing (the head expects \"mm\")");
  // Every head parameter in the bundled sets carries the head's unit, and a parameter the head
  // does not know keeps its unit as documentation (tracks-only sets).
  for (const char* name : {"baseline", "revised"}) {
    ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/" + name + ".json");
    for (const ParameterSpec& spec : set.parameters()) {
      const HeadParameter* head = find_head_parameter(spec.name);
      ASSERT_NE(head, nullptr) << spec.name;
      EXPECT_EQ(spec.unit, head->unit) << name << " " << spec.name;
    }
  }
  d = minimal();
  d["parameters"]["brow_raise"] = json{{"min", 0}, {"max", 1}, {"neutral", 0}, {"unit", "rad"}};
  EXPECT_EQ(error_of(d), "");
}

TEST(ParameterSet, NonFiniteAndMalformedFilesAreRefused) {
  auto p = std::filesystem::temp_directory_path() / "vl_bad_set.json";
  { std::ofstream(p) << "{ \"format\": "; }
  EXPECT_THROW(ParameterSet::load(p), InputError);
  { std::ofstream(p) << minimal().dump().replace(minimal().dump().find("0.9"), 3, "1e999"); }
  EXPECT_THROW(ParameterSet::load(p), InputError);
  std::filesystem::remove(p);
}

TEST(ParameterSet, SaveRoundTripsAndHashIsOfTheFile) {
  ParameterSet set = ParameterSet::from_json(minimal(), "p.json");
  auto p = std::filesystem::temp_directory_path() / "vl_set_roundtrip.json";
  set.save(p);
  ParameterSet back = ParameterSet::load(p);
  EXPECT_EQ(back.sha256(), sha256_file(p));
  EXPECT_EQ(back.sha256(), set.sha256());
  EXPECT_EQ(back.to_json(), set.to_json());
  std::filesystem::remove(p);
}

TEST(ParameterSet, ContextSectionRoundTrips) {
  json d = minimal();
  d["context"]["s+uw"]["lip_protrusion"] = json{{"target", 0.5}};
  ParameterSet set = ParameterSet::from_json(d, "p.json");
  const Definition* ctx = set.context_definition(Phoneme::S, Phoneme::UW, 1);
  ASSERT_NE(ctx, nullptr);
  EXPECT_DOUBLE_EQ(ctx->target, 0.5);
  EXPECT_EQ(set.context_definition(Phoneme::S, Phoneme::IY, 1), nullptr);
  ParameterSet back = ParameterSet::from_json(set.to_json(), "x");
  EXPECT_DOUBLE_EQ(back.context_definition(Phoneme::S, Phoneme::UW, 1)->target, 0.5);
  d["context"]["s-uw"] = json::object();
  EXPECT_NE(error_of(d).find("context.s-uw"), std::string::npos);
}

json with_offglide() {
  json d = minimal();
  d["segments"]["ay"]["jaw_rotation"] = json{{"target", 11.0}};
  d["segments"]["ay"]["offglide"] = json{{"onset_peak_fraction", 0.3},
                                         {"peak_fraction", 0.8},
                                         {"definitions", {{"jaw_rotation", {{"target", 4.0}, {"alpha", 2.0}}}}}};
  return d;
}

TEST(ParameterSet, OffglideBlockResolvesRoundTripsAndLeavesPlainSetsAlone) {
  const ParameterSet set = ParameterSet::from_json(with_offglide(), "p.json");
  const Offglide* g = set.offglide(Phoneme::AY);
  ASSERT_NE(g, nullptr);
  EXPECT_DOUBLE_EQ(g->onset_peak_fraction, 0.3);
  EXPECT_DOUBLE_EQ(g->peak_fraction, 0.8);
  const Definition* off = set.offglide_definition(Phoneme::AY, 0);
  ASSERT_NE(off, nullptr);
  EXPECT_DOUBLE_EQ(off->target, 4.0);
  EXPECT_DOUBLE_EQ(off->alpha, 2.0);
  EXPECT_DOUBLE_EQ(off->theta_anticipatory, 12.0);  // missing field: from /ay/'s own definition
  EXPECT_EQ(set.offglide_definition(Phoneme::AY, 1), nullptr);  // lip_protrusion: not listed
  EXPECT_EQ(set.offglide(Phoneme::AA), nullptr);
  EXPECT_DOUBLE_EQ(set.definition(Phoneme::AY, 0).target, 11.0);  // the onset is the ordinary definition
  const ParameterSet back = ParameterSet::from_json(set.to_json(), "x");
  EXPECT_EQ(back.to_json(), set.to_json());
  EXPECT_DOUBLE_EQ(back.offglide_definition(Phoneme::AY, 0)->target, 4.0);
  EXPECT_TRUE(set.to_json()["segments"]["ay"].contains("offglide"));
  // A set without the block writes no trace of it: its bytes and hash are what they always were.
  const ParameterSet plain = ParameterSet::from_json(minimal(), "p.json");
  EXPECT_FALSE(plain.has_offglides());
  EXPECT_EQ(plain.to_json().dump().find("offglide"), std::string::npos);
}

TEST(ParameterSet, BadOffglideBlocksNameTheField) {
  json d = with_offglide();
  d["segments"]["ay"]["offglide"]["peak_fraction"] = 0.2;
  EXPECT_EQ(error_of(d), "p.json: segments.ay.offglide.peak_fraction: must be > onset_peak_fraction and <= 1");
  d = with_offglide();
  d["segments"]["ay"]["offglide"].erase("onset_peak_fraction");
  EXPECT_EQ(error_of(d), "p.json: segments.ay.offglide.onset_peak_fraction: missing");
  d = with_offglide();
  d["segments"]["ay"]["offglide"]["definitions"]["jaw_rotation"]["target"] = 40;
  EXPECT_NE(error_of(d).find("segments.ay.offglide.definitions.jaw_rotation.target: target 40"), std::string::npos);
  d = with_offglide();
  d["segments"]["ay"]["offglide"]["definitions"]["nose"] = json::object();
  EXPECT_NE(error_of(d).find("segments.ay.offglide.definitions.nose: unknown parameter"), std::string::npos);
  d = with_offglide();
  d["segments"]["ay"]["offglide"]["definitions"] = json::object();
  EXPECT_NE(error_of(d).find("segments.ay.offglide.definitions: must be an object listing"), std::string::npos);
  d = with_offglide();
  d["segments"]["ay"]["offglide"]["peak"] = 1;
  EXPECT_NE(error_of(d).find("segments.ay.offglide.peak: unknown field"), std::string::npos);
  d = with_offglide();
  d["segments"]["ay"]["offglide"]["definitions"]["jaw_rotation"]["alpha"] = -1;
  EXPECT_EQ(error_of(d), "p.json: segments.ay.offglide.definitions.jaw_rotation.alpha: must be > 0");
}

TEST(ParameterSet, BundledSetsDefineEveryPhonemeForTheRequiredParameters) {
  for (const char* name : {"baseline", "revised"}) {
    ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/" + name + ".json");
    for (const HeadParameter& head : kHeadParameters) {
      const std::string r(head.name);
      auto k = set.index_of(r);
      ASSERT_TRUE(k) << name << " lacks " << r;
      for (Phoneme p : all_phonemes()) EXPECT_TRUE(set.is_listed(p, *k)) << name << " " << arpabet(p) << " " << r;
    }
  }
}

TEST(ParameterSet, BaselineIsPhoneticallySensible) {
  ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  auto target = [&](Phoneme p, const char* param) { return set.definition(p, *set.index_of(param)).target; };
  auto neutral = [&](const char* param) { return set.parameters()[*set.index_of(param)].neutral; };
  for (Phoneme p : {Phoneme::P, Phoneme::B, Phoneme::M}) EXPECT_GT(target(p, "lower_lip_raise"), 2.0);
  for (Phoneme p : {Phoneme::F, Phoneme::V}) EXPECT_GT(target(p, "lower_lip_tuck"), 0.5);
  for (Phoneme p : {Phoneme::UW, Phoneme::OW, Phoneme::W}) {
    EXPECT_GT(target(p, "lip_rounding"), 0.5);
    EXPECT_GT(target(p, "lip_protrusion"), 5.0);
  }
  EXPECT_GT(target(Phoneme::IY, "mouth_width"), neutral("mouth_width") + 3);
  EXPECT_GT(target(Phoneme::AA, "jaw_rotation"), 3 * target(Phoneme::IY, "jaw_rotation"));
  // The velum is lowered for the nasals only; oral sounds raise it above the rest value.
  for (Phoneme p : {Phoneme::M, Phoneme::N, Phoneme::NG}) EXPECT_EQ(target(p, "velum_opening"), 1.0);
  for (Phoneme p : {Phoneme::B, Phoneme::D, Phoneme::S, Phoneme::IY, Phoneme::AA, Phoneme::L})
    EXPECT_LT(target(p, "velum_opening"), neutral("velum_opening"));
  EXPECT_GT(target(Phoneme::TH, "tongue_tip_advance"), 10);
  EXPECT_GT(target(Phoneme::L, "tongue_tip_height"), 10);
  EXPECT_GT(target(Phoneme::K, "tongue_body_height"), 8);
}

// Vowel height, /er/, /w/ and the tongue's shape in both bundled sets: each check fails on the
// tables as they were.
TEST(ParameterSet, BundledTongueShapesFollowThePhonetics) {
  for (const char* name : {"baseline", "revised"}) {
    ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/" + name + ".json");
    auto target = [&](Phoneme p, const char* param) { return set.definition(p, *set.index_of(param)).target; };
    auto neutral = [&](const char* param) { return set.parameters()[*set.index_of(param)].neutral; };
    // Front vowels from high to low: /iy/ > /ih/ > /eh/ > /ae/ (/ae/ is low, /eh/ mid).
    EXPECT_GT(target(Phoneme::IY, "tongue_body_height"), target(Phoneme::IH, "tongue_body_height")) << name;
    EXPECT_GT(target(Phoneme::IH, "tongue_body_height"), target(Phoneme::EH, "tongue_body_height")) << name;
    EXPECT_GT(target(Phoneme::EH, "tongue_body_height"), target(Phoneme::AE, "tongue_body_height") + 2.0) << name;
    EXPECT_GT(target(Phoneme::AE, "jaw_rotation"), target(Phoneme::EH, "jaw_rotation")) << name;
    // /er/: a bunched, retroflex-like tongue: tip raised and drawn back, body raised.
    EXPECT_GT(target(Phoneme::ER, "tongue_tip_height"), neutral("tongue_tip_height") + 4.0) << name;
    EXPECT_LT(target(Phoneme::ER, "tongue_tip_advance"), neutral("tongue_tip_advance") - 1.0) << name;
    EXPECT_GT(target(Phoneme::ER, "tongue_body_height"), neutral("tongue_body_height") + 3.0) << name;
    // /w/ is labio-velar: rounded lips and the back of the tongue raised towards the velum, as /uw/.
    EXPECT_GT(target(Phoneme::W, "tongue_body_height"), neutral("tongue_body_height") + 5.0) << name;
    EXPECT_LT(target(Phoneme::W, "tongue_body_advance"), neutral("tongue_body_advance")) << name;
    // The tongue's shape (scripts/make_parameter_sets.py): /s z/ grooved with the sides up,
    // /sh zh/ grooved deeper and bunched, the alveolar stops sealed at the sides, /l/ with its
    // sides lowered, /iy/ root forward and /aa/ root back, /r er/ bunched, /th/ tip spread.
    for (Phoneme p : {Phoneme::S, Phoneme::Z}) {
      EXPECT_GT(target(p, "tongue_groove"), 2.0) << name;
      EXPECT_GT(target(p, "tongue_sides_height"), 3.0) << name;
      EXPECT_LT(target(p, "tongue_tip_width"), 0.0) << name;
    }
    for (Phoneme p : {Phoneme::SH, Phoneme::ZH}) {
      EXPECT_GT(target(p, "tongue_groove"), target(Phoneme::S, "tongue_groove")) << name;
      EXPECT_GT(target(p, "tongue_dorsum_bunch"), 0.2) << name;
    }
    for (Phoneme p : {Phoneme::T, Phoneme::D, Phoneme::N}) EXPECT_GT(target(p, "tongue_sides_height"), 3.0) << name;
    EXPECT_LT(target(Phoneme::L, "tongue_sides_height"), -2.0) << name;
    EXPECT_GT(target(Phoneme::IY, "tongue_root_advance"), 2.0) << name;
    EXPECT_LT(target(Phoneme::AA, "tongue_root_advance"), -2.0) << name;
    for (Phoneme p : {Phoneme::R, Phoneme::ER}) EXPECT_GT(target(p, "tongue_dorsum_bunch"), 0.5) << name;
    EXPECT_GT(target(Phoneme::TH, "tongue_tip_width"), 0.0) << name;
    // Every diphthong has a moving target; no monophthong has one.
    for (Phoneme p : all_phonemes()) {
      const bool diphthong = p == Phoneme::AY || p == Phoneme::AW || p == Phoneme::OY || p == Phoneme::EY || p == Phoneme::OW;
      EXPECT_EQ(set.offglide(p) != nullptr, diphthong) << name << " /" << arpabet(p) << "/";
    }
    // The generator writes the canonical form: what the loader writes back is the file's bytes.
    EXPECT_EQ(set.to_json().dump(2) + "\n", read_file(set.source_path())) << name;
  }
}

}  // namespace
}  // namespace vl
