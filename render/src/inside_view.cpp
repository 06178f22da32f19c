#include "visemelab/render/inside_view.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "visemelab/head/proximity.hpp"
#include "visemelab/render/head_renderer.hpp"

#include "visemelab/common/error.hpp"

namespace vl::render {

namespace {

struct NamedView {
  InsideView view;
  const char* name;
};
constexpr NamedView kViews[] = {
    {InsideView::Front, "front"}, {InsideView::Side, "side"}, {InsideView::SideCut, "side-cut"}, {InsideView::Top, "top"}};

}  // namespace

InsideView inside_view_from_name(const std::string& name) {
  for (const NamedView& v : kViews)
    if (name == v.name) return v.view;
  throw OptionError("view", "unknown inside view '" + name + "' (front, side, side-cut, top)");
}

std::string inside_view_name(InsideView view) {
  for (const NamedView& v : kViews)
    if (view == v.view) return v.name;
  return "side-cut";
}

std::vector<std::string> inside_view_names() {
  std::vector<std::string> names;
  for (const NamedView& v : kViews) names.emplace_back(v.name);
  return names;
}

void InsideViewOptions::validate() const {
  if (!(transparency >= 0.0f && transparency < 1.0f)) {
    throw OptionError("transparency", "must be at least 0 and below 1, got " + std::to_string(transparency));
  }
  if (!(contact_distance_mm > 0.0 && contact_distance_mm <= 5.0)) {
    throw OptionError("contact_distance_mm", "must be above 0 and at most 5 mm, got " + std::to_string(contact_distance_mm));
  }
}

View view_of(InsideView view) {
  switch (view) {
    case InsideView::Front: return View::InsideFront;
    case InsideView::Side: return View::InsideSide;
    case InsideView::SideCut: return View::SideCut;
    case InsideView::Top: return View::Top;
  }
  return View::SideCut;
}

std::optional<InsideView> inside_view_of(View view) {
  switch (view) {
    case View::InsideFront: return InsideView::Front;
    case View::InsideSide: return InsideView::Side;
    case View::SideCut: return InsideView::SideCut;
    case View::Top: return InsideView::Top;
    default: return std::nullopt;
  }
}

FaceLandmarks landmarks_of(const head::Head& head) {
  FaceLandmarks marks;
  marks.mouth_centre_mm = head.mouth_centre_mm();
  marks.left_eye_mm = head.eye_centre_mm(false);
  marks.right_eye_mm = head.eye_centre_mm(true);
  marks.upper_incisor_mm = head.upper_incisor_edge_mm();
  marks.soft_palate_mm = head.palate_point_mm(1.0, 0.0);
  return marks;
}

Camera make_inside_camera(InsideView view, const head::Head& head, double aspect) {
  return make_camera(view_of(view), landmarks_of(head), aspect);
}

DrawStyle inside_style(const InsideViewOptions& options) {
  options.validate();
  using head::Material;
  DrawStyle style;
  for (Material hidden : {Material::Skin, Material::Cavity, Material::EyeWhite, Material::Iris, Material::Pupil})
    style.set_opacity(hidden, 0.0f);
  // The section shows every part cut at the midline as it is; elsewhere what lies between the
  // eye and the tongue is see-through.
  const float see_through = options.view == InsideView::SideCut ? 1.0f : 1.0f - options.transparency;
  for (Material m : {Material::Teeth, Material::Gums, Material::Palate}) style.set_opacity(m, see_through);
  style.set_opacity(Material::Lips, options.lips ? see_through : 0.0f);
  return style;
}

std::vector<float> tongue_contact(const head::Head& head, const head::HeadMesh& deformed, double contact_distance_mm) {
  std::vector<float> contact(deformed.positions_mm.size(), 0.0f);
  for (std::size_t i = 0; i < contact.size(); ++i) {
    if (deformed.materials[i] != head::Material::Tongue) continue;
    // 1 up to the contact distance, falling to 0 at twice it: the weights interpolate across a
    // triangle like the gap itself, so the renderer's threshold of one half draws the surface
    // within 1.5 contact distances of the roof, not the vertices' one-rings.
    const std::optional<double> gap = head.roof_gap_mm(deformed.positions_mm[i]);
    if (gap) contact[i] = static_cast<float>(std::clamp((2.0 * contact_distance_mm - *gap) / contact_distance_mm, 0.0, 1.0));
  }
  return contact;
}

std::vector<PointMark> electrode_marks(const std::vector<glm::vec3>& positions_mm, const std::vector<bool>& touched,
                                       float diameter_px) {
  std::vector<PointMark> marks;
  for (std::size_t k = 0; k < positions_mm.size(); ++k) {
    const bool on = k < touched.size() && touched[k];
    // As a palatogram draws them: a touched electrode filled black, an untouched one open.
    marks.push_back({positions_mm[k], on ? glm::vec3(0.05f) : glm::vec3(1.0f), on ? glm::vec3(0.95f) : glm::vec3(0.15f),
                     diameter_px});
  }
  return marks;
}

InsideDrawing::InsideDrawing(const head::Head& head, const InsideViewOptions& options, std::vector<glm::vec3> electrodes_mm)
    : head_(&head), options_(options), style_(inside_style(options)), sensor_distance_mm_(options.contact_distance_mm) {
  if (options.view == InsideView::Top) electrodes_mm_ = std::move(electrodes_mm);
}

const DrawStyle& InsideDrawing::prepare(HeadRenderer& renderer, const head::HeadMesh& deformed) {
  renderer.set_highlight(tongue_contact(*head_, deformed, options_.contact_distance_mm));
  if (!electrodes_mm_.empty()) {
    const head::ProximitySensors sensors(electrodes_mm_, head::ProximityOptions{sensor_distance_mm_});
    sensors.sense(deformed.positions_mm, head_->tongue_triangle_indices(), touched_);
    style_.marks = electrode_marks(electrodes_mm_, touched_);
  }
  return style_;
}

}  // namespace vl::render
