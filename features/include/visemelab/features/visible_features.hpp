// What a speechreader can see in each clip of a stimulus set: the features folder that
// `visemelab observe` writes and the visible observer of `visemelab simulate` reads
// (docs/formats.md §13, "Visible-speech features").
//
// A features folder holds, for every clip of one or more stimulus sets, a trajectory of
// per-frame feature vectors: appearance features of the mouth region (low-order 2-D DCT
// coefficients of the grey mouth region of interest, the same for every talker) and, for
// synthetic talkers, geometric features measured on the head itself (empty for video). Files:
//   FEATURES/features.csv    one row per frame, pinned columns (talker, word, frame, time_s, ...)
//   FEATURES/features.json   what produced them: sets and their manifests' SHA-256, each
//                            talker's mouth region and where it came from, each clip's hash
// features.json is written last, so a folder with it is complete.
//
//   vl::features::VisibleFeatures f = vl::features::VisibleFeatures::load("features/baseline");
//   const vl::features::ClipFeatures* c = f.find("baseline", "bin");
//   c->appearance[k];   // frame k's DCT coefficients (f.appearance_names)
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vl::features {

inline constexpr const char* kFeaturesFormat = "visemelab.features.v1";

/// A rectangle of a frame in pixels, top-left origin (x right, y down).
struct MouthRoi {
  int x_px = 0, y_px = 0, width_px = 0, height_px = 0;
  bool operator==(const MouthRoi&) const = default;
};

/// One talker of the observed sets.
struct TalkerFeatures {
  std::string talker;
  std::string kind;                 ///< "synthetic" or "video"
  int frame_width_px = 0, frame_height_px = 0;
  MouthRoi mouth_roi;
  std::string roi_source;           ///< how the region was found (landmarks, or given)
};

/// One clip's trajectories: appearance[k] and geometry[k] are frame k's vectors.
struct ClipFeatures {
  std::string talker, word;
  std::string clip_sha256;          ///< of the clip the features were measured on
  double fps = 0.0;
  std::vector<std::vector<double>> appearance;  ///< frames x appearance_names.size()
  std::vector<std::vector<double>> geometry;    ///< frames x geometry_names.size(); empty for video talkers
  std::size_t frames() const { return appearance.size(); }
};

/// A stimulus set that was observed.
struct ObservedSet {
  std::string folder;               ///< as given to observe
  std::string manifest_sha256;
};

struct VisibleFeatures {
  std::string software_version;
  std::string appearance_method;    ///< description of the appearance features (features.json)
  std::vector<std::string> appearance_names;  ///< "dct_0_0", "dct_1_0", ... (u horizontal, v vertical)
  std::vector<std::string> geometry_names;    ///< geometry_column_names() or empty
  std::vector<ObservedSet> sets;
  std::vector<TalkerFeatures> talkers;        ///< sorted by name
  std::vector<ClipFeatures> clips;            ///< sorted by talker, then word

  /// The clip of (talker, word), or nullptr; word comparison is case-insensitive.
  const ClipFeatures* find(std::string_view talker, std::string_view word) const;
  const TalkerFeatures* talker(std::string_view name) const;

  /// Reads DIR/features.json and DIR/features.csv. Throws InputError naming the file and line
  /// or JSON key: an unknown format, a header that is not the pinned one, a number that is not
  /// finite, a clip whose frames are not 0, 1, ... as many as features.json says, a row of a
  /// clip features.json does not list, a geometry cell given for a video talker.
  static VisibleFeatures load(const std::filesystem::path& dir);
  /// Writes both files atomically (the CSV first, features.json last). Creates DIR.
  void write(const std::filesystem::path& dir) const;
};

/// The geometric features of a synthetic talker's frame, in this order (docs/formats.md §13).
const std::vector<std::string>& geometry_column_names();

/// Merges several features folders' contents; a (talker, word) in two of them is
/// InputError naming both folders.
VisibleFeatures merge(const std::vector<VisibleFeatures>& parts, const std::vector<std::filesystem::path>& dirs);

}  // namespace vl::features
