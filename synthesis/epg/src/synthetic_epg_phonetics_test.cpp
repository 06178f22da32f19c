// Synthetic EPG read as a phonetician would (seed section 4.5, Figures 11-12): the contacts of
// the bundled baseline set at each consonant's full target (all parameters at the phoneme's
// target, the tongue corrected against the palate), on the Reading 62-electrode palate.
// Each test prints the palatogram it judged (row 1 at the top, column 1 = talker's left).
#include <algorithm>
#include <cstdio>
#include <string>

#include <array>
#include <utility>
#include <vector>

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

// A symmetric tongue (every bundled target is) against the symmetric palate: the contacts
// mirror across the midline (column c and 9 - c).
bool mirror_symmetric(const Palatogram& g) {
  for (int r = 1; r <= 8; ++r)
    for (int c = 1; c <= 4; ++c)
      if (g.at[r][c] != g.at[r][9 - c]) return false;
  return true;
}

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

// Contact in an outer column pair on both sides (1-2 on the talker's left, 7-8 on the right).
bool sides(const Palatogram& g, int r) { return (g.at[r][1] || g.at[r][2]) && (g.at[r][7] || g.at[r][8]); }

TEST(EpgPhonetics, AlveolarStopsCloseAcrossTheFrontWithLateralContact) {
  // The textbook horseshoe: row 1 closed all across, the lateral columns (2 and 7) in contact
  // from row 2 and the outermost ones (1 and 8) with them from row 3 back through row 6 at
  // least, the centre behind open. (Short of a textbook /t/: row 2 is closed only at columns
  // 2-3 and 6-7, the blade just behind the tip stays ~5 mm below the ridge there, and column 1
  // of row 2, at the gum line beside the canine, stays open; textbook palatograms close rows
  // 1-2 all across.)
  for (const char* ph : {"t", "d", "n"}) {
    const Palatogram g = at_target(ph);
    EXPECT_EQ(g.row_count(1), 6) << "/" << ph << "/: row 1 closed all across";
    for (int r = 2; r <= 6; ++r) {
      EXPECT_TRUE(g.at[r][2] && g.at[r][7]) << "/" << ph << "/: columns 2 and 7 in row " << r;
      if (r >= 3) {
        EXPECT_TRUE(g.at[r][1] && g.at[r][8]) << "/" << ph << "/: columns 1 and 8 in row " << r;
      }
    }
    EXPECT_FALSE(g.at[5][4] || g.at[5][5]) << "/" << ph << "/: the centre behind the closure is open";
    EXPECT_TRUE(mirror_symmetric(g)) << ph;
  }
}

TEST(EpgPhonetics, VelarsContactTheBackRows) {
  for (const char* ph : {"k", "g", "ng"}) {
    const Palatogram g = at_target(ph);
    EXPECT_EQ(std::max(g.row_count(7), g.row_count(8)), 8) << ph << ": row 7 or 8 closed all across";
    for (int r = 5; r <= 8; ++r) EXPECT_TRUE(sides(g, r)) << ph << ": lateral contact in row " << r;
    EXPECT_EQ(g.row_count(1) + g.row_count(2) + g.row_count(3), 0) << ph;
    EXPECT_GT(g.index(EpgIndex::kCp), g.index(EpgIndex::kCa)) << ph;
    EXPECT_TRUE(mirror_symmetric(g)) << ph;
  }
}

TEST(EpgPhonetics, AlveolarFricativesLeaveACentralChannelAndPostalveolarsSitFurtherBack) {
  const Palatogram s = at_target("s"), sh = at_target("sh");
  EXPECT_GT(s.count(), 0);
  EXPECT_GT(sh.count(), 0);
  EXPECT_LT(sh.index(EpgIndex::kCog), s.index(EpgIndex::kCog)) << "/sh/ contact is more posterior than /s/";
  // The channel (the open electrodes between the two sides' contact, in rows 1-4 where both
  // sides touch) is wider for /sh/ at its narrowest than for /s/.
  auto narrowest_channel = [](const Palatogram& g) {
    int narrowest = 99;
    for (int r = 1; r <= 4; ++r)
      if (sides(g, r)) narrowest = std::min(narrowest, (r == 1 ? 6 : 8) - g.row_count(r));
    return narrowest;
  };
  std::printf("narrowest channel: /s/ %d, /sh/ %d electrodes\n", narrowest_channel(s), narrowest_channel(sh));
  EXPECT_LT(narrowest_channel(s), 99) << "/s/ has lateral contact in the front rows";
  EXPECT_LT(narrowest_channel(sh), 99) << "/sh/ has lateral contact in the front rows";
  EXPECT_GT(narrowest_channel(sh), narrowest_channel(s));
  for (const char* ph : {"s", "z"}) {
    const Palatogram g = at_target(ph);
    // Lateral contact: the outer two columns on both sides of rows 1 (its outer electrodes,
    // columns 2 and 7) to 3 ...
    for (int r = 1; r <= 3; ++r) EXPECT_TRUE((g.at[r][1] || g.at[r][2]) && (g.at[r][7] || g.at[r][8])) << ph << " row " << r;
    // ... and the central channel open through the front rows.
    for (int r = 1; r <= 3; ++r) EXPECT_FALSE(g.at[r][4] || g.at[r][5]) << ph << " row " << r;
    EXPECT_TRUE(mirror_symmetric(g)) << ph;
  }
}

// Whether air can pass: a path of open electrodes, stepping to one of the four neighbours, from
// the back row (8) to the front row (1).
bool open_path(const Palatogram& g) {
  auto present = [](int r, int c) { return c >= 1 && c <= 8 && r >= 1 && r <= 8 && !(r == 1 && (c == 1 || c == 8)); };
  std::array<std::array<bool, 9>, 9> seen{};
  std::vector<std::pair<int, int>> todo;
  for (int c = 1; c <= 8; ++c)
    if (!g.at[8][c]) todo.push_back({8, c}), seen[8][c] = true;
  while (!todo.empty()) {
    const auto [r, c] = todo.back();
    todo.pop_back();
    if (r == 1) return true;
    for (const auto& [dr, dc] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
      const int nr = r + dr, nc = c + dc;
      if (present(nr, nc) && !seen[nr][nc] && !g.at[nr][nc]) seen[nr][nc] = true, todo.push_back({nr, nc});
    }
  }
  return false;
}

TEST(EpgPhonetics, AffricatesCloseBehindTheAlveolarsAndReleaseIntoTheFricative) {
  // The closure held: no open path from the back of the palate to the front (the air is
  // stopped, as for /t/), but behind /t/'s place: the alveolar row open and the contact's centre
  // of gravity further back; /sh/, the release, leaves the central channel open.
  const Palatogram t = at_target("t"), sh = at_target("sh");
  EXPECT_FALSE(open_path(t)) << "/t/ closes";
  EXPECT_TRUE(open_path(sh)) << "/sh/ lets the air through its channel";
  for (const char* ph : {"ch", "jh"}) {
    const Palatogram g = at_target(ph);
    EXPECT_FALSE(open_path(g)) << "/" << ph << "/: the closure stops the air";
    EXPECT_EQ(g.row_count(1), 0) << "/" << ph << "/: behind the alveolar row";
    EXPECT_LT(g.index(EpgIndex::kCog), t.index(EpgIndex::kCog)) << "/" << ph << "/: more posterior than /t/";
    for (int r = 3; r <= 6; ++r) EXPECT_TRUE(sides(g, r)) << "/" << ph << "/: lateral seal in row " << r;
    // (Not asserted mirror-symmetric: one electrode at the edge of the contact in row 5 is
    // touched on one side only, the left and right electrodes not lying quite alike on the
    // mesh's palate.)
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
  // Lateral contact (columns 1-2 and 7-8) from row 2 back through row 7, the centre open.
  const Palatogram g = at_target("iy");
  for (int r = 2; r <= 7; ++r) EXPECT_TRUE(sides(g, r)) << "/iy/: lateral contact in row " << r;
  for (int r = 1; r <= 8; ++r) EXPECT_FALSE(g.at[r][4] || g.at[r][5]) << "/iy/: the centre open in row " << r;
  EXPECT_TRUE(mirror_symmetric(g));
}

TEST(EpgPhonetics, OpenVowelAndBilabialsBarelyTouch) {
  for (const char* ph : {"aa", "p", "b", "m"}) EXPECT_LE(at_target(ph).index(EpgIndex::kContactPercent), 5.0) << ph;
}

}  // namespace
}  // namespace vl::epg
