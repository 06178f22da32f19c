// Synthetic EPG read as a phonetician would (seed section 4.5, Figures 11-12): the contacts of
// the bundled baseline set at each consonant's full target (all parameters at the phoneme's
// target, the tongue corrected against the palate), on the Reading 62-electrode palate.
// Each test prints the palatogram it judged (row 1 at the top, column 1 = talker's left).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "visemelab/epg/indices.hpp"
#include "visemelab/epg/synthetic_epg.hpp"

namespace vl::epg {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
const SyntheticEpg& epg() {
  static const SyntheticEpg e(baseline(),
                              ElectrodeLayout::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/epg_layouts/reading62.json"), {});
  return e;
}

// The contact grid at a phoneme's target: grid[row][column], rows and columns from 1.
struct Palatogram {
  bool at[9][9] = {};
  std::vector<bool> contact;
  int row_count(int r) const {
    int n = 0;
    for (int c = 1; c <= 8; ++c) n += at[r][c];
    return n;
  }
  int count() const {
    int n = 0;
    for (int r = 1; r <= 8; ++r) n += row_count(r);
    return n;
  }
  double index(EpgIndex i) const { return EpgIndexer(epg().ids(), {i}, "test")(contact)[0]; }
};

Palatogram at_target(const char* arpabet) {
  const Phoneme p = phoneme_from_arpabet(arpabet).value();
  std::vector<double> v;
  for (std::size_t k = 0; k < baseline().parameter_count(); ++k) v.push_back(baseline().definition(p, k).target);
  head::HeadMesh m = epg().head().neutral();
  epg().head().deform(v, m);
  Palatogram g;
  g.contact = epg().contacts(m);
  for (std::size_t i = 0; i < g.contact.size(); ++i) g.at[epg().electrodes()[i].id.row][epg().electrodes()[i].id.column] = g.contact[i];
  std::printf("/%s/ %d contacts, COG %.2f\n", arpabet, g.count(), g.index(EpgIndex::kCog));
  for (int r = 1; r <= 8; ++r) {
    std::printf("  ");
    for (int c = 1; c <= 8; ++c) std::printf("%c", r == 1 && (c == 1 || c == 8) ? ' ' : g.at[r][c] ? '#' : '.');
    std::printf("\n");
  }
  return g;
}

TEST(EpgPhonetics, AlveolarStopsCloseAcrossTheFrontWithLateralContact) {
  for (const char* ph : {"t", "d", "n"}) {
    const Palatogram g = at_target(ph);
    EXPECT_EQ(g.row_count(1), 6) << "/" << ph << "/: row 1 closed all across";
    EXPECT_TRUE(g.at[2][1] && g.at[2][8]) << "/" << ph << "/: contact along both sides";
  }
}

TEST(EpgPhonetics, VelarsContactTheBackRows) {
  for (const char* ph : {"k", "g", "ng"}) {
    const Palatogram g = at_target(ph);
    EXPECT_GE(g.row_count(7) + g.row_count(8), 6) << ph;
    EXPECT_EQ(g.row_count(1) + g.row_count(2) + g.row_count(3), 0) << ph;
    EXPECT_GT(g.index(EpgIndex::kCp), g.index(EpgIndex::kCa)) << ph;
  }
}

TEST(EpgPhonetics, AlveolarFricativesLeaveACentralChannelAndPostalveolarsSitFurtherBack) {
  const Palatogram s = at_target("s"), sh = at_target("sh");
  EXPECT_GT(s.count(), 0);
  EXPECT_GT(sh.count(), 0);
  EXPECT_LT(sh.index(EpgIndex::kCog), s.index(EpgIndex::kCog)) << "/sh/ contact is more posterior than /s/";
  for (const char* ph : {"s", "z"}) {
    const Palatogram g = at_target(ph);
    // Lateral contact: the outer two columns on both sides of rows 1 (its outer electrodes,
    // columns 2 and 7) to 3 ...
    for (int r = 1; r <= 3; ++r) EXPECT_TRUE((g.at[r][1] || g.at[r][2]) && (g.at[r][7] || g.at[r][8])) << ph << " row " << r;
    // ... and the central channel open through the front rows.
    for (int r = 1; r <= 3; ++r) EXPECT_FALSE(g.at[r][4] || g.at[r][5]) << ph << " row " << r;
  }
}

TEST(EpgPhonetics, LateralTouchesTheFrontCentreWithASideOpen) {
  const Palatogram g = at_target("l");
  EXPECT_TRUE(g.at[1][4] && g.at[1][5]) << "front central contact";
  bool left_open = true, right_open = true;
  for (int r = 3; r <= 8; ++r) {
    left_open = left_open && !g.at[r][1];
    right_open = right_open && !g.at[r][8];
  }
  EXPECT_TRUE(left_open || right_open) << "air escapes along at least one side";
}

TEST(EpgPhonetics, HighFrontVowelTouchesTheSidesWithTheCentreOpen) {
  const Palatogram g = at_target("iy");
  int lateral = 0, central = 0;
  for (int r = 2; r <= 8; ++r) {
    lateral += g.at[r][1] + g.at[r][2] + g.at[r][7] + g.at[r][8];
    central += g.at[r][4] + g.at[r][5];
  }
  EXPECT_GE(lateral, 4);
  EXPECT_EQ(central, 0);
}

TEST(EpgPhonetics, OpenVowelAndBilabialsBarelyTouch) {
  for (const char* ph : {"aa", "p", "b", "m"}) EXPECT_LE(at_target(ph).index(EpgIndex::kContactPercent), 5.0) << ph;
}

}  // namespace
}  // namespace vl::epg
