// The bundled internal visemes (seed section 9, Table 2) and the loader's refusals.
#include "visemelab/tutor/internal_visemes.hpp"

#include <gtest/gtest.h>

#include <set>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::tutor {
namespace {

Phoneme ph(const char* s) { return phoneme_from_arpabet(s).value(); }

TEST(InternalVisemes, BundledSetIsTable2) {
  const InternalVisemes v = InternalVisemes::load(InternalVisemes::bundled_path());
  ASSERT_EQ(v.visemes().size(), 10u);
  // Each viseme's representative and members (seed section 9), and no consonant twice.
  const std::vector<std::pair<const char*, std::vector<const char*>>> want = {
      {"th", {"th", "dh"}}, {"s", {"s", "z"}},  {"sh", {"sh", "zh"}}, {"ch", {"ch", "jh"}}, {"d", {"t", "d", "n"}},
      {"g", {"k", "g", "ng"}}, {"l", {"l"}}, {"r", {"r"}}, {"w", {"w"}}, {"y", {"y"}}};
  for (const auto& [rep, members] : want) {
    const InternalViseme* x = v.of(ph(rep));
    ASSERT_NE(x, nullptr) << rep;
    EXPECT_EQ(x->representative, ph(rep));
    EXPECT_EQ(x->phonemes.size(), members.size()) << x->name;
    for (const char* m : members) EXPECT_EQ(v.of(ph(m)), x) << m;
    EXPECT_FALSE(x->child.empty());
    EXPECT_FALSE(x->therapist.empty());
    EXPECT_TRUE(x->views.front().preferred) << x->name;
  }
  for (const char* none : {"p", "b", "m", "f", "v", "hh", "aa", "iy"}) EXPECT_EQ(v.of(ph(none)), nullptr) << none;
  // Table 2: the preferred views, and lips only for the rounded sounds.
  const std::vector<std::pair<const char*, TutorView>> preferred = {{"th", TutorView::Top},     {"s", TutorView::SideCut},
                                                                    {"sh", TutorView::SideCut}, {"d", TutorView::Top},
                                                                    {"g", TutorView::SideCut},  {"l", TutorView::Top},
                                                                    {"w", TutorView::SideCut},  {"y", TutorView::Top}};
  for (const auto& [rep, view] : preferred) EXPECT_EQ(view_name(v.of(ph(rep))->views.front().view), view_name(view)) << rep;
  std::set<std::string> with_lips;
  for (const InternalViseme& x : v.visemes())
    if (x.lips) with_lips.insert(std::string(arpabet(x.representative)));
  EXPECT_EQ(with_lips, (std::set<std::string>{"sh", "ch", "r", "w"}));
  // /ch/: the closure held, then the release into /sh/.
  const InternalViseme* ch = v.of(ph("ch"));
  ASSERT_EQ(ch->phases.size(), 2u);
  EXPECT_EQ(ch->phases[0].phoneme, ph("ch"));
  EXPECT_EQ(ch->phases[1].phoneme, ph("sh"));
  EXPECT_EQ(v.named("lateral"), v.of(ph("l")));
}

TEST(InternalVisemes, BadFilesNameTheJsonPath) {
  const test::TempDir dir("internal_visemes");
  const std::string good = read_file(InternalVisemes::bundled_path());
  const auto refused = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const auto path = dir.write("v.json", text);
    try {
      InternalVisemes::load(path);
      return std::string("accepted");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  const std::string file = (dir / "v.json").string() + ": ";
  EXPECT_EQ(refused(R"("representative": "th")", R"("representative": "s")"),
            file + "visemes[0].representative: /s/ is not one of the viseme's phonemes");
  EXPECT_EQ(refused(R"({"view": "top", "preferred": true}, {"view": "side-cut"})", R"({"view": "top"}, {"view": "side-cut"})"),
            file + "visemes[0].views: exactly one view must be preferred, 0 are");
  EXPECT_EQ(refused(R"({"view": "side-cut"}],)", R"({"view": "x-ray"}],)"),
            file + "visemes[0].views[1].view: 'x-ray' is not a view (front, side, side-cut, top)");
  EXPECT_EQ(refused(R"("phonemes": ["s", "z"])", R"("phonemes": ["s", "th"])"),
            file + "visemes[1].phonemes: /th/ is already in 'interdental'");
  EXPECT_EQ(refused(R"("phonemes": ["th", "dh"])", R"("phonemes": ["th", "qq"])"),
            file + "visemes[0].phonemes[1]: 'qq' is not an ARPAbet phoneme");
  EXPECT_EQ(refused(R"("lips": false,)", R"("lips": false, "colour": 1,)"), file + "visemes[0].colour: unknown key");
}

}  // namespace
}  // namespace vl::tutor
