// Synthetic EPG on the bundled head: where the electrodes sit, that contact follows the tongue
// (none at rest, contact when the tongue is pushed up, mirror-symmetric for a symmetric tongue),
// and the recording's frames and ids.
#include "visemelab/epg/synthetic_epg.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "visemelab/common/error.hpp"

namespace vl::epg {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
const ElectrodeLayout& reading() {
  static const ElectrodeLayout l = ElectrodeLayout::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/epg_layouts/reading62.json");
  return l;
}
const SyntheticEpg& epg() {
  static const SyntheticEpg e(baseline(), reading(), {});
  return e;
}
std::vector<double> neutral() {
  std::vector<double> v;
  for (const ParameterSpec& p : baseline().parameters()) v.push_back(p.neutral);
  return v;
}
void set(std::vector<double>& v, const std::string& name, double value) { v[baseline().index_of(name).value()] = value; }
head::HeadMesh deformed(const std::vector<double>& values) {
  head::HeadMesh m = epg().head().neutral();
  epg().head().deform(values, m);
  return m;
}
const PlacedElectrode& electrode(int row, int column) {
  for (const PlacedElectrode& e : epg().electrodes())
    if (e.id.row == row && e.id.column == column) return e;
  throw std::out_of_range("no electrode r" + std::to_string(row) + "c" + std::to_string(column));
}

TEST(EpgSynthetic, ElectrodesRunFromTheRidgeToTheJunctionAndAcrossTheArch) {
  ASSERT_EQ(epg().electrodes().size(), 62u);
  // Rows go back (z decreases) from row 1 to row 8; row 8 is ~46 mm behind row 1 (the palate's length).
  for (int r = 1; r < 8; ++r) EXPECT_GT(electrode(r, 4).position_mm.z, electrode(r + 1, 4).position_mm.z) << r;
  EXPECT_NEAR(electrode(1, 4).position_mm.z - electrode(8, 4).position_mm.z, 46.0, 2.0);
  // Column 1 is the talker's left (+x), column 8 the right; mirror images of each other.
  for (int r = 2; r <= 8; ++r) {
    const glm::vec3 left = electrode(r, 1).position_mm, right = electrode(r, 8).position_mm;
    EXPECT_GT(left.x, 5.0f) << r;
    EXPECT_NEAR(left.x, -right.x, 1e-3) << r;
    EXPECT_NEAR(left.y, right.y, 1e-3) << r;
    EXPECT_NEAR(left.z, right.z, 1e-3) << r;
  }
  // On the palate, normals pointing down into the mouth.
  for (const PlacedElectrode& e : epg().electrodes()) {
    EXPECT_NEAR(glm::length(e.normal), 1.0f, 1e-4) << e.id.name();
    EXPECT_LT(e.normal.y, 0.0f) << e.id.name();
  }
}

TEST(EpgSynthetic, NoContactAtRest) {
  const std::vector<bool> c = epg().contacts(epg().head().neutral());
  EXPECT_EQ(std::count(c.begin(), c.end(), true), 0);
  for (const double d : epg().distances_mm(epg().head().neutral())) EXPECT_GT(d, 0.5);
}

TEST(EpgSynthetic, ContactFollowsTheTongueAndIsMirrorSymmetric) {
  std::vector<double> v = neutral();
  set(v, "tongue_body_height", 16.0);   // the bundled range's ends
  set(v, "tongue_tip_height", 18.0);
  set(v, "tongue_sides_height", 13.0);
  const head::HeadMesh m = deformed(v);
  const std::vector<bool> c = epg().contacts(m);
  const auto touched = std::count(c.begin(), c.end(), true);
  EXPECT_GT(touched, 6) << "a tongue raised to its limits touches the palate";
  // A symmetric tongue: r<r>c<k> touched exactly when r<r>c<9-k> is.
  for (std::size_t i = 0; i < c.size(); ++i) {
    const ElectrodeId id = epg().electrodes()[i].id;
    std::size_t mirror = c.size();
    for (std::size_t j = 0; j < c.size(); ++j)
      if (epg().electrodes()[j].id.row == id.row && epg().electrodes()[j].id.column == 9 - id.column) mirror = j;
    ASSERT_LT(mirror, c.size());
    EXPECT_EQ(c[i], c[mirror]) << id.name();
  }
  // Agrees with the distances.
  const std::vector<double> d = epg().distances_mm(m);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c[i], d[i] <= 0.5) << i;
}

TEST(EpgSynthetic, RecordsOneFramePerTracksFrame) {
  Tracks t;
  for (const ParameterSpec& p : baseline().parameters()) t.names.push_back(p.name);
  const std::vector<double> rest = neutral();
  std::vector<double> up = rest;
  set(up, "tongue_body_height", 16.0);
  set(up, "tongue_tip_height", 18.0);
  t.time_s = {0.0, 0.01, 0.02};
  for (const std::vector<double>* frame : {&rest, static_cast<const std::vector<double>*>(&up), &rest}) t.values.insert(t.values.end(), frame->begin(), frame->end());
  const EpgRecording rec = epg().record(t);
  rec.check();
  ASSERT_EQ(rec.frames.size(), 3u);
  EXPECT_EQ(rec.electrodes, epg().ids());
  EXPECT_EQ(rec.frames[1].time_s, 0.01);
  EXPECT_EQ(rec.frames[1].contact, epg().contacts(deformed(up)));
  EXPECT_EQ(rec.frames[0].contact, rec.frames[2].contact);
  t.names[0] = "not_a_parameter";
  EXPECT_THROW(epg().record(t), std::invalid_argument);
}

TEST(EpgSynthetic, ContactDistanceIsValidated) {
  for (const double bad : {0.0, -1.0, 6.0, std::nan("")}) {
    try {
      SyntheticEpg(baseline(), reading(), {.contact_distance_mm = bad});
      FAIL() << bad;
    } catch (const OptionError& e) {
      EXPECT_EQ(e.field(), "contact_distance_mm");
    }
  }
}

}  // namespace
}  // namespace vl::epg

