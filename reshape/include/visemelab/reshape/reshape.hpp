// Reshaping the canonical head to a new talker (seed section 6, Figure 14; after Kent, Parent &
// Carlson 1992 and Shepard 1968): the canonical mesh, its connectivity untouched, moved onto a
// target head whose landmarks an operator has marked.
//
//   const vl::head::Head canonical(set);
//   vl::reshape::TargetMesh target = vl::reshape::read_target_mesh("ann.ply");
//   vl::reshape::Landmarks marked = vl::reshape::read_landmarks("ann-landmarks.json");
//   vl::reshape::ReshapeResult r = vl::reshape::reshape(canonical, target, marked, {"ann.ply", "ann-landmarks.json"});
//
// The steps (reshape.cpp says why each is as it is):
//  1. Align: the similarity that takes the target's landmarks onto the canonical ones in the
//     least-squares sense (Umeyama). Its scale says whether the target is in millimetres: a head
//     must come out between half and twice the canonical size, so a target in centimetres or in
//     tenths of a millimetre is refused.
//  2. Register the features: Shepard interpolation of what is left of each landmark's
//     displacement moves the canonical head so that its landmarks land on the target's.
//  3. Project the face: each face vertex, so moved, is sent along its ray from the head's skin
//     centre onto the target; where it meets the target triangle gives its position (its
//     barycentric coordinates on that triangle). The same rays are the visibility test: a ray
//     that crosses the target more than once (a fold: an ear) or not at all (a hole) leaves its
//     vertex unprojected, and such patches are stretched over from their projected
//     surroundings (a harmonic fill of the projection's offsets); too many folds in one place is
//     an error naming the landmark nearest, and so is a target that covers too little of the face.
//  4. The parts handled apart: the lips follow the registered mouth with the face's fit at the
//     vermilion border carried inwards (so upper and lower lip, a slit apart, move alike and stay
//     closed); the teeth, gums, tongue, palate, velum, pharynx and the back of the cavity move as
//     one rigid piece with the mouth centre, each eye with its pupil; none is projected.
//  5. Size: the result is scaled back to the target's own size, in the head's frame
//     (docs/formats.md §4).
#pragma once
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"
#include "visemelab/reshape/landmarks.hpp"
#include "visemelab/reshape/similarity.hpp"
#include "visemelab/reshape/target_mesh.hpp"

namespace vl::reshape {

struct ReshapeOptions {
  /// The target's size against the canonical head's (by the landmarks' similarity) must lie in
  /// [min_size_ratio, max_size_ratio]: outside, the target's units are not millimetres.
  double min_size_ratio = 0.5, max_size_ratio = 2.0;
  /// A landmark farther than this (mm, at the canonical size) from where the similarity of all
  /// of them puts it is refused as misplaced (left for right, a wrong point).
  double max_landmark_residual_mm = 40.0;
  /// A face landmark (one the face's projection places) farther than this (mm) from the
  /// target's surface along its ray is refused: it was not marked on this mesh.
  double max_landmark_off_surface_mm = 2.0;
  /// Shepard's inverse-distance power (2: Shepard's own choice).
  double shepard_power = 2.0;
  /// The share of the face's vertices whose rays cross the target more than once (folds), over
  /// the whole face and within the region of one landmark (its nearest face vertices), above
  /// which the target is refused as not star-shaped.
  double max_folded_share = 0.10;
  double max_region_folded_share = 0.5;
  /// Rays through holes (a scan's missing crown, the open neck) are stretched over like folds
  /// but are no sign of a bad shape; the face's rays must still meet the target at least this
  /// often (of all face vertices), or it is refused as not covering the head.
  double min_projected_share = 0.5;
  /// Throws vl::OptionError naming the field.
  void validate() const;
};

/// Where the target was read from, for errors and for the talker file.
struct ReshapeSources {
  std::string target;     ///< the mesh file
  std::string landmarks;  ///< the landmarks file
};

/// The face vertices nearest one landmark that the visibility test left unprojected.
struct RegionReport {
  std::string landmark;
  std::size_t face_vertices = 0;  ///< of the region
  std::size_t folded = 0;         ///< rays crossing the target more than once
  std::size_t missed = 0;         ///< rays through a hole
};

struct ReshapeResult {
  /// Per canonical vertex: the talker at rest (every parameter 0), head frame, the target's size.
  std::vector<glm::vec3> positions_mm;
  Landmarks landmarks;          ///< the head's landmarks on the result
  Landmarks target_landmarks;   ///< the marked ones carried into the same frame
  /// Target coordinates -> the result's frame (a rotation and translation: the size is kept).
  Similarity target_to_head;
  double size_ratio = 1.0;      ///< the target's size / the canonical head's
  double similarity_rms_mm = 0.0;  ///< landmarks' rms distance after the similarity alone (target size)
  double landmark_max_error_mm = 0.0;  ///< largest |landmark - target landmark| on the result
  std::size_t face_vertices = 0, projected = 0, folded = 0, missed = 0;
  std::vector<RegionReport> not_star_shaped;  ///< regions with any unprojected vertex, most first
  std::size_t flipped_triangles = 0;   ///< triangles whose normal turned against the canonical one's
  std::size_t degenerate_triangles = 0;  ///< triangles of (near) zero area (< 1e-6 mm^2)
  double target_to_canonical_scale() const { return 1.0 / size_ratio; }
};

/// `canonical` must be the canonical head (no shape). Bad input (a landmark missing or unknown,
/// landmarks that fix no similarity, units off, a misplaced landmark, a landmark off the
/// target's surface, a target far from star-shaped) is an InputError naming the file and the landmark or region.
ReshapeResult reshape(const head::Head& canonical, const TargetMesh& target, const Landmarks& marked, const ReshapeSources& sources,
                      const ReshapeOptions& options = {});

}  // namespace vl::reshape
