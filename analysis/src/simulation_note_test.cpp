// The simulation record beside a trials CSV: found by the naming rule, its kind and summary read,
// a broken one refused naming the file and key.
#include "visemelab/analysis/simulation_note.hpp"

#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl {
namespace {

TEST(SimulationNotes, ReadsTheRecordBesideEachTrialsFileThatHasOne) {
  test::TempDir dir("simulation_note");
  const auto a = dir.write("a.csv", "x\n"), b = dir.write("b.csv", "x\n");
  dir.write("a.observer.json", R"({"format": "visemelab.simulated-observer.v1", "kind": "visible", "summary": "from the clips"})");
  const auto notes = simulation_notes({{a, ""}, {b, ""}});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].trials, a);
  EXPECT_EQ(notes[0].record, dir / "a.observer.json");
  EXPECT_EQ(notes[0].kind, "visible");
  EXPECT_EQ(notes[0].summary, "from the clips");
  dir.write("b.observer.json", R"({"format": "visemelab.simulated-observer.v1", "kind": 3})");
  EXPECT_EQ(test::error_of([&] { simulation_notes({{b, ""}}); }),
            (dir / "b.observer.json").string() + ": kind: missing or not a string");
  dir.write("b.observer.json", R"({"format": "other"})");
  EXPECT_EQ(test::error_of([&] { simulation_notes({{b, ""}}); }),
            (dir / "b.observer.json").string() + ": format: expected 'visemelab.simulated-observer.v1'");
}

}  // namespace
}  // namespace vl
