// EditSession (edit_session.hpp): one slider moved and saved changes that one value of the file,
// byte for byte everywhere else; undo and redo; a drag is one step; a fit's changes one step;
// a sparse hand-written file keeps its shape; values the set cannot hold are refused by name.
#include "visemelab/workbench/edit_session.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::workbench {
namespace {

namespace fs = std::filesystem;

fs::path baseline_path() { return fs::path(VISEMELAB_SOURCE_DIR) / "data/parameter_sets/baseline.json"; }
Phoneme ph(const char* s) { return phoneme_from_arpabet(s).value(); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(EditSession, OneTargetMovedAndSavedChangesOnlyThatLine) {
  const test::TempDir dir("edit_session");
  EditSession s = EditSession::open(baseline_path());
  const std::size_t k = s.set().index_of("tongue_tip_height").value();
  const double before = s.set().definition(ph("t"), k).target;
  s.set_value(ph("t"), k, Field::Target, 16.2);
  EXPECT_TRUE(s.modified());
  ASSERT_EQ(s.changes().size(), 1u);
  EXPECT_EQ(s.changes()[0].before, before);
  EXPECT_EQ(s.changes()[0].after, 16.2);
  const fs::path out = dir / "edited.json";
  s.save(out);
  EXPECT_FALSE(s.modified());
  EXPECT_EQ(s.path(), out);

  const std::vector<std::string> a = lines(read_file(baseline_path())), b = lines(read_file(out));
  ASSERT_EQ(a.size(), b.size());
  std::vector<std::size_t> differing;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) differing.push_back(i);
  ASSERT_EQ(differing.size(), 1u);
  EXPECT_NE(b[differing[0]].find("\"target\": 16.2,"), std::string::npos) << b[differing[0]];
  const ParameterSet back = ParameterSet::load(out);
  EXPECT_EQ(back.definition(ph("t"), k).target, 16.2);
  EXPECT_EQ(back.definition(ph("d"), k).target, s.loaded().definition(ph("d"), k).target);
}

TEST(EditSession, UndoRedoAndADragIsOneStep) {
  EditSession s = EditSession::open(baseline_path());
  const std::size_t k = s.set().index_of("jaw_rotation").value();
  const double start = s.set().definition(ph("aa"), k).target;
  s.set_value(ph("aa"), k, Field::Target, 10.0);
  s.set_value(ph("aa"), k, Field::Target, 11.0, true);
  s.set_value(ph("aa"), k, Field::Target, 12.5, true);  // the drag goes on: still one step
  EXPECT_EQ(s.steps(), 1u);
  EXPECT_EQ(s.undo_label(), "jaw_rotation of /aa/");
  s.set_value(ph("aa"), k, Field::Alpha, 2.0, true);    // another field: a new step
  EXPECT_EQ(s.steps(), 2u);
  EXPECT_EQ(s.undo_label(), "jaw_rotation alpha of /aa/");
  EXPECT_EQ(s.changes().size(), 2u);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.set().definition(ph("aa"), k).target, 12.5);
  EXPECT_EQ(s.set().definition(ph("aa"), k).alpha, s.loaded().definition(ph("aa"), k).alpha);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.set().definition(ph("aa"), k).target, start);
  EXPECT_FALSE(s.modified());
  EXPECT_FALSE(s.undo());
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.set().definition(ph("aa"), k).target, 12.5);
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.set().definition(ph("aa"), k).alpha, 2.0);
  EXPECT_FALSE(s.redo());
  // A new edit after an undo drops what could have been redone.
  s.undo();
  s.set_value(ph("aa"), k, Field::C, 1.5);
  EXPECT_FALSE(s.can_redo());
  // Values are kept to 0.0001: a float slider's 16.200000762939453 is 16.2.
  s.set_value(ph("aa"), k, Field::Target, static_cast<double>(16.2f));
  EXPECT_EQ(s.set().definition(ph("aa"), k).target, 16.2);
}

TEST(EditSession, AFitsChangesAreOneStep) {
  EditSession s = EditSession::open(baseline_path());
  const std::size_t tip = s.set().index_of("tongue_tip_height").value(), body = s.set().index_of("tongue_body_height").value();
  s.apply({{ph("t"), tip, Field::Target, 0, 14.0}, {ph("t"), body, Field::Target, 0, 3.0}, {ph("k"), body, Field::Target, 0, 9.0}},
          "fit to contours mri.csv");
  EXPECT_EQ(s.steps(), 1u);
  EXPECT_EQ(s.undo_label(), "fit to contours mri.csv");
  EXPECT_EQ(s.changes().size(), 3u);
  EXPECT_EQ(s.set().definition(ph("k"), body).target, 9.0);
  s.undo();
  EXPECT_FALSE(s.modified());
}

TEST(EditSession, ASparseFileKeepsItsShape) {
  const test::TempDir dir("edit_session_sparse");
  // The set's own parameters, one pair listed with its target only; /aa/ not listed at all.
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(read_file(baseline_path()));
  doc["name"] = "sparse";
  doc["segments"] = {{"t", {{"tongue_tip_height", {{"target", 15.0}}}}}};
  const fs::path in = dir.write("sparse.json", doc.dump(4) + "\n");
  EditSession s = EditSession::open(in);
  const std::size_t tip = s.set().index_of("tongue_tip_height").value(), jaw = s.set().index_of("jaw_rotation").value();
  s.set_value(ph("t"), tip, Field::Alpha, 3.0);
  s.set_value(ph("aa"), jaw, Field::Target, 12.0);
  const nlohmann::ordered_json patched = s.document();
  nlohmann::ordered_json expected = doc;
  expected["segments"]["t"]["tongue_tip_height"]["alpha"] = 3.0;
  expected["segments"]["aa"]["jaw_rotation"]["target"] = 12.0;
  EXPECT_EQ(patched, expected);
  EXPECT_EQ(patched["segments"]["t"]["tongue_tip_height"].size(), 2u);  // no default fields written out
  const fs::path out = dir / "sparse-edited.json";
  s.save(out);
  const ParameterSet back = ParameterSet::load(out);
  EXPECT_EQ(back.definition(ph("t"), tip).alpha, 3.0);
  EXPECT_EQ(back.definition(ph("aa"), jaw).target, 12.0);
  EXPECT_EQ(back.definition(ph("aa"), jaw).alpha, back.defaults().alpha);
}

TEST(EditSession, RefusesWhatTheSetCannotHoldNamingTheField) {
  EditSession s = EditSession::open(baseline_path());
  const std::size_t tip = s.set().index_of("tongue_tip_height").value();
  const ParameterSpec& spec = s.set().parameters()[tip];
  EXPECT_EQ(test::option_error([&] { s.set_value(ph("t"), tip, Field::Target, spec.max + 1); }),
            "segments.t.tongue_tip_height.target: " + std::to_string(static_cast<int>(spec.max + 1)) + ".0000 is outside [" +
                std::to_string(static_cast<int>(spec.min)) + ".0000, " + std::to_string(static_cast<int>(spec.max)) + ".0000]");
  EXPECT_EQ(test::option_error([&] { s.set_value(ph("t"), tip, Field::Alpha, 0.0); }),
            "segments.t.tongue_tip_height.alpha: must be > 0, got 0.0000");
  EXPECT_FALSE(s.modified());
  EXPECT_EQ(test::error_of([] { EditSession::open("/nonexistent/set.json"); }).rfind("/nonexistent/set.json", 0), 0u);
}

}  // namespace
}  // namespace vl::workbench
