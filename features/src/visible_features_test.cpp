#include "visemelab/features/visible_features.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::features {
namespace {

VisibleFeatures two_talkers() {
  VisibleFeatures f;
  f.software_version = "test";
  f.appearance_method = "dct";
  f.appearance_names = {"dct_0_0", "dct_1_0"};
  f.geometry_names = geometry_column_names();
  f.sets = {{"stim/a", std::string(64, 'a')}};
  f.talkers = {{"head", "synthetic", 640, 480, {10, 20, 100, 80}, "landmarks"},
               {"natural", "video", 320, 240, {5, 6, 50, 40}, "given"}};
  ClipFeatures a{"head", "bin", std::string(64, 'b'), 30.0, {{0.5, 0.1}, {0.25, -1.0 / 3}}, {}};
  a.geometry = {{0, 50, 0, 0, 0, 0}, {8.5, 48, 1, 120, 30, 10}};
  ClipFeatures b{"natural", "bin", std::string(64, 'c'), 25.0, {{0.1, 0.2}}, {}};
  f.clips = {a, b};
  return f;
}

TEST(VisibleFeatures, RoundTripsExactly) {
  test::TempDir dir("features");
  const VisibleFeatures f = two_talkers();
  f.write(dir / "out");
  const VisibleFeatures back = VisibleFeatures::load(dir / "out");
  ASSERT_EQ(back.clips.size(), 2u);
  EXPECT_EQ(back.find("head", "BIN")->appearance, f.clips[0].appearance);
  EXPECT_EQ(back.find("head", "bin")->geometry, f.clips[0].geometry);
  EXPECT_TRUE(back.find("natural", "bin")->geometry.empty());
  EXPECT_EQ(back.talker("natural")->mouth_roi, (MouthRoi{5, 6, 50, 40}));
  EXPECT_EQ(back.talker("head")->kind, "synthetic");
  EXPECT_EQ(back.find("natural", "bin")->fps, 25.0);
  EXPECT_EQ(back.find("nobody", "bin"), nullptr);
}

TEST(VisibleFeatures, BadRowsNameTheFileAndLine) {
  test::TempDir dir("features");
  two_talkers().write(dir / "out");
  const auto csv = dir / "out" / "features.csv";
  std::string text = read_file(csv);
  const std::string good = text;
  // Line 3 is frame 1 of (head, bin): make its first DCT cell not a number.
  auto line_start = [&](int line) {
    std::size_t at = 0;
    for (int k = 1; k < line; ++k) at = text.find('\n', at) + 1;
    return at;
  };
  text.replace(text.find("0.25", line_start(3)), 4, "nan");
  write_file_atomically(csv, text);
  EXPECT_EQ(test::error_of([&] { VisibleFeatures::load(dir / "out"); }),
            csv.string() + ":3: column 'dct_0_0': 'nan' is not a finite number");
  // A frame out of order.
  text = good;
  const std::size_t l3 = line_start(3);
  text.replace(text.find(",1,", l3), 3, ",2,");
  write_file_atomically(csv, text);
  EXPECT_NE(test::error_of([&] { VisibleFeatures::load(dir / "out"); }).find(csv.string() + ":3: column 'frame': expected 1"),
            std::string::npos);
  // A geometry cell for the video talker.
  text = good;
  text.insert(text.size() - 1, "7");
  write_file_atomically(csv, text);
  EXPECT_NE(test::error_of([&] { VisibleFeatures::load(dir / "out"); }).find(":4: column 'tongue_visible_mm2': must be empty"),
            std::string::npos);
  // A missing features.json names it.
  std::filesystem::remove(dir / "out" / "features.json");
  EXPECT_NE(test::error_of([&] { VisibleFeatures::load(dir / "out"); }).find("features.json: missing"), std::string::npos);
}

TEST(VisibleFeatures, MergeRefusesAClipInTwoFolders) {
  const VisibleFeatures f = two_talkers();
  EXPECT_NE(test::error_of([&] { merge({f, f}, {"a", "b"}); }).find("clip (head, bin) is also in a/features.json"),
            std::string::npos);
  VisibleFeatures only_head = f, only_natural = f;
  only_head.clips.pop_back();
  only_head.talkers.pop_back();
  only_natural.clips.erase(only_natural.clips.begin());
  only_natural.talkers.erase(only_natural.talkers.begin());
  only_natural.geometry_names.clear();
  const VisibleFeatures m = merge({only_natural, only_head}, {"a", "b"});
  EXPECT_EQ(m.clips.size(), 2u);
  EXPECT_EQ(m.geometry_names, geometry_column_names());
}

}  // namespace
}  // namespace vl::features
