// Camera views of the head, framed from its landmarks the way a lipreading video is shot.
//
// `front` (default) shows the whole head, chin to crown, with the mouth in the lower middle
// of the picture (about 68% of the way down) and a long lens (18° vertical field of view, like a
// camera a couple of metres away). `three-quarter` turns the camera 35° and `side` 90° about the
// head's vertical axis towards the head's left (+x), keeping the same framing distance.
// `cutaway` is the mid-sagittal section (seed section 4.1, Figure 4; a textbook view of the
// articulators): the head's left half (x > 0) is clipped away and the camera looks from +x at
// the cut, framed on the mouth cavity from the lips to the velum and the pharyngeal wall; the
// inside is not darkened and the cut faces are filled flat in section colours (head_renderer.cpp).
//
// The views inside the mouth (the speech tutor's, inside_view.hpp, which says how they are drawn)
// are framed on the mouth: `inside-front` on the oral cavity from in front, `inside-side` on the
// tongue from the head's left, `side-cut` as the cutaway, and `top` looking down on the palate
// with the front of the mouth at the top of the picture and the talker's left on the left (as a
// palatogram).
//
//   vl::render::FaceLandmarks marks{head.mouth_centre_mm(), head.eye_centre_mm(false), head.eye_centre_mm(true)};
//   vl::render::Camera cam = vl::render::make_camera(vl::render::view_from_name("front"), marks, 640.0 / 480.0);
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace vl::render {

enum class View { Front, ThreeQuarter, Side, Cutaway, InsideFront, InsideSide, SideCut, Top };

/// "front", "three-quarter", "side", "cutaway", "inside-front", "inside-side", "side-cut" or
/// "top"; anything else is OptionError("view", ...).
View view_from_name(const std::string& name);
std::string view_name(View view);
std::vector<std::string> view_names();

/// Neutral-mesh points the framing is derived from (millimetres, head coordinates).
struct FaceLandmarks {
  glm::vec3 mouth_centre_mm{0.0f};
  glm::vec3 left_eye_mm{-32.0f, 70.0f, -15.0f};
  glm::vec3 right_eye_mm{32.0f, 70.0f, -15.0f};
  glm::vec3 upper_incisor_mm{0.0f, 3.0f, -2.0f};   ///< the upper incisors' incisal edge, midline
  glm::vec3 soft_palate_mm{0.0f, 12.0f, -50.0f};   ///< the hard/soft palate junction, midline
};

struct Camera {
  glm::mat4 view{1.0f};        ///< head (world) millimetres -> eye space
  glm::mat4 projection{1.0f};  ///< eye space -> clip space
  glm::vec3 position_mm{0.0f}; ///< eye point in head coordinates
  glm::vec3 right{1.0f, 0.0f, 0.0f}, up{0.0f, 1.0f, 0.0f}, forward{0.0f, 0.0f, -1.0f};  ///< world axes of the camera
  /// Cutaway only: draw the points p with dot(plane, (p, 1)) >= 0 (head mm).
  std::optional<glm::vec4> clip_plane_mm;
};

Camera make_camera(View view, const FaceLandmarks& marks, double aspect);

}  // namespace vl::render
