// with_sides (sides.hpp): a set given per side keeps every definition on both sides.
#include "visemelab/synthesis/sides.hpp"

#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"

namespace vl {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(ParameterSet::bundled_path("baseline"));
  return set;
}

TEST(Sides, EverySidedParameterSplitInPlaceWithItsDefinitions) {
  const ParameterSet two = with_sides(baseline());
  EXPECT_EQ(two.name(), baseline().name() + "-sides");
  // 22 parameters, 9 of them sided: 31, in the set's order with each side where its parameter was.
  ASSERT_EQ(two.parameter_count(), 31u);
  EXPECT_EQ(two.parameters()[0].name, "jaw_rotation");
  EXPECT_EQ(two.parameters()[2].name, "mouth_width_left");
  EXPECT_EQ(two.parameters()[3].name, "mouth_width_right");
  EXPECT_FALSE(two.index_of("upper_lip_raise").has_value());
  EXPECT_FALSE(two.index_of("jaw_rotation_left").has_value());
  EXPECT_FALSE(two.index_of("tongue_tip_height_left").has_value());
  for (const char* side : {"upper_lip_raise_left", "upper_lip_raise_right"}) {
    const std::size_t k = two.index_of(side).value(), b = baseline().index_of("upper_lip_raise").value();
    EXPECT_EQ(two.parameters()[k].min, baseline().parameters()[b].min);
    for (const Phoneme p : all_phonemes()) {
      EXPECT_EQ(two.definition(p, k).target, baseline().definition(p, b).target) << side << " " << arpabet(p);
      EXPECT_EQ(two.definition(p, k).alpha, baseline().definition(p, b).alpha);
    }
  }
  // A diphthong's offglide lists mouth_width: both sides carry it.
  const Phoneme aw = phoneme_from_arpabet("aw").value();
  const Definition* right = two.offglide_definition(aw, two.index_of("mouth_width_right").value());
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->target, baseline().offglide_definition(aw, baseline().index_of("mouth_width").value())->target);
}

TEST(Sides, OnlyNamedParametersAndRefusalsNameTheParameter) {
  const ParameterSet one = with_sides(baseline(), {"lower_lip_tuck"});
  EXPECT_EQ(one.parameter_count(), baseline().parameter_count() + 1);
  EXPECT_TRUE(one.index_of("lower_lip_tuck_right").has_value());
  EXPECT_TRUE(one.index_of("upper_lip_raise").has_value());
  try {
    with_sides(baseline(), {"jaw_rotation"});
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "sides");
    EXPECT_NE(std::string(e.what()).find("'jaw_rotation' cannot be given per side"), std::string::npos) << e.what();
  }
  try {
    with_sides(one, {"lower_lip_tuck"});
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("'lower_lip_tuck' is not a parameter of set"), std::string::npos) << e.what();
  }
  // Already per side: nothing left to split, the set comes back as it was (renamed).
  EXPECT_EQ(with_sides(with_sides(baseline())).parameter_count(), 31u);
}

}  // namespace
}  // namespace vl
