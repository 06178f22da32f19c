#include "visemelab/render/camera.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "visemelab/common/error.hpp"

namespace vl::render {

namespace {

struct NamedView {
  View view;
  const char* name;
};
constexpr NamedView kViews[] = {{View::Front, "front"},          {View::ThreeQuarter, "three-quarter"},
                                {View::Side, "side"},            {View::Cutaway, "cutaway"},
                                {View::InsideFront, "inside-front"}, {View::InsideSide, "inside-side"},
                                {View::SideCut, "side-cut"},     {View::Top, "top"}};

}  // namespace

View view_from_name(const std::string& name) {
  for (const NamedView& v : kViews)
    if (name == v.name) return v.view;
  std::string known;
  for (const NamedView& v : kViews) known += (known.empty() ? "" : ", ") + std::string(v.name);
  throw OptionError("view", "unknown view '" + name + "' (" + known + ")");
}

std::string view_name(View view) {
  for (const NamedView& v : kViews)
    if (view == v.view) return v.name;
  return "front";
}

std::vector<std::string> view_names() {
  std::vector<std::string> names;
  for (const NamedView& v : kViews) names.emplace_back(v.name);
  return names;
}

namespace {

/// A perspective camera at the distance from `target` along `towards` (unit) at which the long
/// lens of the face views (18 degrees vertical) frames half_height_mm above and below the target.
Camera look_at(const glm::vec3& target, const glm::vec3& towards, const glm::vec3& up, float half_height_mm, double aspect) {
  const float fov_deg = 18.0f;
  const float distance_mm = half_height_mm / std::tan(glm::radians(0.5f * fov_deg));
  Camera cam;
  cam.position_mm = target + distance_mm * towards;
  cam.view = glm::lookAt(cam.position_mm, target, up);
  cam.projection = glm::perspective(glm::radians(fov_deg), static_cast<float>(aspect), distance_mm - 150.0f, distance_mm + 150.0f);
  const glm::mat4 inverse = glm::inverse(cam.view);
  cam.right = glm::vec3(inverse[0]);
  cam.up = glm::vec3(inverse[1]);
  cam.forward = -glm::vec3(inverse[2]);
  return cam;
}

/// The views inside the mouth, framed on it.
Camera inside_camera(View view, const FaceLandmarks& marks, double aspect) {
  const glm::vec3 mouth = marks.mouth_centre_mm;
  if (view == View::InsideFront) {
    // The oral cavity through the parted lips and the teeth, from the chin to the nose.
    return look_at(mouth + glm::vec3(0.0f, 2.0f, -20.0f), {0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f}, 30.0f, aspect);
  }
  if (view == View::InsideSide) {
    // From the head's left, the whole tongue from the lips to the pharynx, as the cut frames it.
    return look_at(mouth + glm::vec3(0.0f, 2.0f, -42.0f), {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 45.0f, aspect);
  }
  // Top: from above, the arch of the upper teeth from the incisors to behind the hard palate.
  // Up in the picture is +z (the front of the mouth); the camera's right is then -x, so the head's
  // left (+x) is on the picture's left.
  const float z_mid = 0.5f * (marks.upper_incisor_mm.z + marks.soft_palate_mm.z) - 4.0f;
  return look_at({mouth.x, marks.soft_palate_mm.y, z_mid}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 36.0f, aspect);
}

// The mid-sagittal cutaway: looking from +x at the plane x = 0, the mouth cavity framed from
// in front of the lips to behind the velum (about 120 mm wide at 4:3).
Camera cutaway_camera(const FaceLandmarks& marks, double aspect) {
  const float half_height_mm = 45.0f, fov_deg = 18.0f;
  const float distance_mm = half_height_mm / std::tan(glm::radians(0.5f * fov_deg));
  const glm::vec3 target = marks.mouth_centre_mm + glm::vec3(0.0f, 2.0f, -42.0f);
  Camera cam;
  cam.position_mm = target + glm::vec3(distance_mm, 0.0f, 0.0f);
  cam.view = glm::lookAt(cam.position_mm, target, glm::vec3(0.0f, 1.0f, 0.0f));
  cam.projection = glm::perspective(glm::radians(fov_deg), static_cast<float>(aspect), 0.5f * distance_mm, distance_mm + 300.0f);
  const glm::mat4 inverse = glm::inverse(cam.view);
  cam.right = glm::vec3(inverse[0]);
  cam.up = glm::vec3(inverse[1]);
  cam.forward = -glm::vec3(inverse[2]);
  cam.clip_plane_mm = glm::vec4(-1.0f, 0.0f, 0.0f, marks.mouth_centre_mm.x);  // keeps x <= the midline
  return cam;
}

}  // namespace

Camera make_camera(View view, const FaceLandmarks& marks, double aspect) {
  if (view == View::Cutaway || view == View::SideCut) return cutaway_camera(marks, aspect);
  if (view == View::InsideFront || view == View::InsideSide || view == View::Top) return inside_camera(view, marks, aspect);
  // Framing in units of d, the mouth-to-eye height: the picture spans 3.6 d, from 1.15 d below
  // the mouth (chin and upper neck) to 1.45 d above the eyes (top of the skull), as a
  // lipreading video frames a head; the mouth sits 0.65 d below the centre (about 68% down).
  const glm::vec3 eyes = 0.5f * (marks.left_eye_mm + marks.right_eye_mm);
  const float d = std::max(20.0f, eyes.y - marks.mouth_centre_mm.y);
  const float half_height_mm = 1.8f * d;
  const float fov_deg = 18.0f;
  const float distance_mm = half_height_mm / std::tan(glm::radians(0.5f * fov_deg));
  // Pivot: at the picture's centre height, about the depth of the head's vertical axis, so the
  // turned views keep the head in frame.
  const glm::vec3 pivot{marks.mouth_centre_mm.x, marks.mouth_centre_mm.y + 0.65f * d,
                        marks.mouth_centre_mm.z - 1.2f * d};
  float yaw_deg = 0.0f;
  if (view == View::ThreeQuarter) yaw_deg = 35.0f;
  if (view == View::Side) yaw_deg = 90.0f;
  const float yaw = glm::radians(yaw_deg);
  // Front camera sits on +z looking down -z; turning it moves it towards +x.
  const glm::vec3 offset{std::sin(yaw) * distance_mm, 0.0f, std::cos(yaw) * distance_mm};
  // Distance measured from the face plane (the lips), not the pivot, so that the front view's
  // framing is what the numbers above say.
  const glm::vec3 face_offset = offset * ((distance_mm + 1.2f * d) / distance_mm);

  Camera cam;
  cam.position_mm = pivot + face_offset;
  cam.view = glm::lookAt(cam.position_mm, pivot, glm::vec3(0.0f, 1.0f, 0.0f));
  const float range_mm = glm::length(face_offset);
  cam.projection = glm::perspective(glm::radians(fov_deg), static_cast<float>(aspect),
                                    std::max(10.0f, range_mm - 400.0f), range_mm + 400.0f);
  const glm::mat4 inverse = glm::inverse(cam.view);
  cam.right = glm::vec3(inverse[0]);
  cam.up = glm::vec3(inverse[1]);
  cam.forward = -glm::vec3(inverse[2]);
  return cam;
}

}  // namespace vl::render
