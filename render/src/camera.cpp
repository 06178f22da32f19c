#include "visemelab/render/camera.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "visemelab/common/error.hpp"

namespace vl::render {

View view_from_name(const std::string& name) {
  if (name == "front") return View::Front;
  if (name == "three-quarter") return View::ThreeQuarter;
  if (name == "side") return View::Side;
  if (name == "cutaway") return View::Cutaway;
  throw OptionError("view", "unknown view '" + name + "' (front, three-quarter, side, cutaway)");
}

std::string view_name(View view) {
  switch (view) {
    case View::Front: return "front";
    case View::ThreeQuarter: return "three-quarter";
    case View::Side: return "side";
    case View::Cutaway: return "cutaway";
  }
  return "front";
}

std::vector<std::string> view_names() { return {"front", "three-quarter", "side", "cutaway"}; }

namespace {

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
  if (view == View::Cutaway) return cutaway_camera(marks, aspect);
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
