// `visemelab observe`: measure what a speechreader can see in every clip of stimulus sets
// (docs/formats.md §13). Each clip is decoded whole (media/decoded_clip.hpp) and every frame's
// mouth region becomes its appearance features (dct_features.hpp), the same way for every
// talker. Synthetic talkers' regions come from the head's lip landmarks and the clip's camera
// (mouth_roi.hpp), their parameter set found from clip.json and checked by SHA-256; a video
// talker's region is given (a lab's camera is fixed). For synthetic talkers the head's own lip
// geometry is measured frame by frame too (lip_geometry.hpp), from the clip's tracks.csv.
//
//   vl::features::ObserveOptions o;
//   o.video_rois["natural"] = {210, 300, 220, 150};
//   vl::features::Observation obs = vl::features::observe_sets({"stim/baseline", "stim/natural"}, o);
//   vl::features::write_observation(obs, "features");
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "visemelab/features/visible_features.hpp"
#include "visemelab/render/image.hpp"

namespace vl::features {

struct ObserveOptions {
  /// Mouth regions of video talkers, by talker name.
  std::map<std::string, MouthRoi> video_rois;
  /// A region for every video talker not named in video_rois.
  std::optional<MouthRoi> default_video_roi;
  bool geometry = true;   ///< measure synthetic talkers' lip geometry (the ID render)
  int workers = 2;        ///< decoding threads
  bool quiet = false;     ///< no progress on stderr
  /// Throws OptionError naming the field: workers 1 to 16.
  void validate() const;
};

/// Features and, per talker, a picture of where its mouth region lies (a frame of its clip at
/// the most open moment with the region outlined, beside the region enlarged).
struct Observation {
  VisibleFeatures features;
  std::map<std::string, render::Image> roi_pictures;
  double wall_s = 0.0;
  std::size_t frames = 0;
};

/// Throws InputError naming the file (manifest, clip.json, parameter set, clip) or OptionError
/// ("video_rois": a video talker without a region, or one outside its frames).
Observation observe_sets(const std::vector<std::filesystem::path>& set_dirs, const ObserveOptions& options);

/// DIR/mouth_roi_<talker>.png for each picture, then the features (features.json last).
void write_observation(const Observation& observation, const std::filesystem::path& dir);

}  // namespace vl::features
