// The internal visemes of the speech tutor (seed section 9, Table 2): groups of consonants that
// look alike inside the mouth (the tongue against the teeth, alveolar ridge and hard palate) and
// unlike every other group, each with its representative phoneme, the views that show it (the
// preferred one first), whether the lips are drawn (they are when the sound rounds them), and
// what to point out, once for a child and once for a therapist. Bundled:
// data/tutor/internal_visemes.json (docs/formats.md §14).
//
//   vl::tutor::InternalVisemes v = vl::tutor::InternalVisemes::load(vl::tutor::InternalVisemes::bundled_path());
//   const vl::tutor::InternalViseme* s = v.of(vl::Phoneme::Z);   // "alveolar fricative", shown as /s/
//   s->views.front().view;                                       // TutorView::SideCut, the preferred
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/common/phoneme.hpp"
#include "visemelab/render/inside_view.hpp"

namespace vl::tutor {

/// The tutor's four views of the mouth (skin and eyes removed): front and side with the teeth,
/// gums and palate 50 % transparent, the mid-sagittal side cut, and the top view through the
/// palate; drawn by render/ (inside_view.hpp), which names them.
using TutorView = render::InsideView;
/// "front", "side", "side-cut", "top".
inline std::string view_name(TutorView v) { return render::inside_view_name(v); }

struct VisemeView {
  TutorView view = TutorView::SideCut;
  bool preferred = false;  ///< the view Table 2 marks as the more useful one
};

/// A stage of a sound shown in more than one picture (/ch/: the closure held, then the release
/// into /sh/).
struct VisemePhase {
  std::string name;
  Phoneme phoneme = Phoneme::SIL;  ///< whose target the picture shows
};

struct InternalViseme {
  std::string name;                  ///< "alveolar fricative"
  std::vector<Phoneme> phonemes;     ///< /s z/
  Phoneme representative = Phoneme::SIL;
  bool lips = false;                 ///< draw the lips (rounded sounds)
  std::vector<VisemeView> views;     ///< 1 or 2, the preferred first
  std::vector<VisemePhase> phases;   ///< empty: one picture at the representative's target
  std::string child, therapist;      ///< what to point out, in one or two sentences each
};

class InternalVisemes {
 public:
  /// Reads and validates a file. Throws InputError("<file>", "<json.path>: <problem>"): an
  /// unknown key, view or phoneme, a representative not among the phonemes, no view or more than
  /// two, not exactly one preferred view, a phoneme in two visemes, an empty instruction.
  static InternalVisemes load(const std::filesystem::path& path);
  /// data/tutor/internal_visemes.json under data_root().
  static std::filesystem::path bundled_path();

  const std::vector<InternalViseme>& visemes() const { return visemes_; }
  /// The viseme a phoneme belongs to, or nullptr (vowels, /p b m f v hh/: no internal viseme).
  const InternalViseme* of(Phoneme p) const;
  const InternalViseme* named(const std::string& name) const;

 private:
  std::vector<InternalViseme> visemes_;
};

}  // namespace vl::tutor
