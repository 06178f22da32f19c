// The views inside the mouth (seed section 9, Table 2: the speech tutor's pictures), each with or
// without the lips, the skin and eyes removed:
//   front     looking at the mouth from in front, teeth, gums and palate 50 % transparent, so
//             the tongue shows through them; tongue-palate contact in yellow;
//   side      the same from the head's left (+x);
//   side-cut  the mid-sagittal section (the cutaway camera, camera.hpp), contact in yellow;
//   top       looking down on the tongue through the palate (the front of the mouth at the top of
//             the picture, the talker's left on the left, as a palatogram), roof 50 % transparent,
//             contact in yellow and the EPG electrodes drawn as dots, filled where touched.
//
// Tongue-palate contact is a property of the deformed mesh: a tongue vertex touches when it lies
// within contact_distance_mm below the roof of the mouth along the collision liner's line
// (Head::roof_gap_mm), which the collision pass (seed section 4.3) leaves at exactly 0 where it
// pressed the tongue onto the roof.
//
//   vl::render::InsideViewOptions opts{vl::render::InsideView::Top, /*lips=*/false};
//   vl::render::Camera cam = vl::render::make_inside_camera(opts.view, head, 640.0 / 480.0);
//   std::vector<float> contact = vl::render::tongue_contact(head, mesh, opts.contact_distance_mm);
//   vl::render::DrawStyle style = vl::render::inside_style(opts);
//   style.marks = vl::render::electrode_marks(positions_mm, touched);  // top view only
//   renderer.set_highlight(contact);
//   renderer.draw(cam, 640, 480, style);
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"
#include "visemelab/render/camera.hpp"
#include "visemelab/render/draw_style.hpp"

namespace vl::render {

enum class InsideView { Front, Side, SideCut, Top };

/// "front", "side", "side-cut", "top"; anything else is OptionError("view", ...).
InsideView inside_view_from_name(const std::string& name);
std::string inside_view_name(InsideView view);
std::vector<std::string> inside_view_names();

struct InsideViewOptions {
  InsideView view = InsideView::SideCut;
  bool lips = true;                   ///< draw the lips (rounded sounds); skin and eyes never
  float transparency = 0.5f;          ///< of teeth, gums, palate and lips in front, side and top
  double contact_distance_mm = 0.5;   ///< a tongue vertex this close under the roof touches it
  /// Throws vl::OptionError naming the field.
  void validate() const;
};

/// The camera views that draw them (camera.hpp: inside-front, inside-side, side-cut, top).
View view_of(InsideView view);
std::optional<InsideView> inside_view_of(View view);

/// The head's landmarks that the cameras are framed from (camera.hpp), every view's.
FaceLandmarks landmarks_of(const head::Head& head);
/// The camera of a view, framed on the mouth: make_camera(view_of(view), landmarks_of(head), aspect).
Camera make_inside_camera(InsideView view, const head::Head& head, double aspect);

/// Which materials are drawn and how see-through (skin, eyes and the mouth pocket's lining
/// hidden; the lips hidden unless options.lips).
DrawStyle inside_style(const InsideViewOptions& options);

/// Per vertex of `deformed` (a mesh `head` deformed), for HeadRenderer::set_highlight: 1 at the
/// tongue vertices within contact_distance_mm of the roof (Head::roof_gap_mm), falling linearly
/// to 0 at twice that; 0 elsewhere. The renderer paints the surface where the weight is at least
/// one half.
std::vector<float> tongue_contact(const head::Head& head, const head::HeadMesh& deformed, double contact_distance_mm);

/// Dots for electrodes at `positions_mm` (on the palate), dark where `touched`, white where not.
std::vector<PointMark> electrode_marks(const std::vector<glm::vec3>& positions_mm, const std::vector<bool>& touched,
                                       float diameter_px = 9.0f);

class HeadRenderer;

/// One view inside the mouth, frame after frame: its style, and per frame the contact highlight
/// and (top view) the electrodes touched, the same 0.5 mm test as synthetic EPG's
/// (head/proximity.hpp). What ClipRenderer and the tutor draw with.
///
///   vl::render::InsideDrawing cut(head, {vl::render::InsideView::SideCut, true}, {});
///   head.deform(values, mesh);
///   renderer.update(mesh);
///   renderer.draw(cut.camera(640.0 / 480.0), 640, 480, cut.prepare(renderer, mesh));
class InsideDrawing {
 public:
  /// `electrodes_mm` are drawn in the top view only (vl::epg::electrode_positions_mm). Throws
  /// vl::OptionError for bad options.
  InsideDrawing(const head::Head& head, const InsideViewOptions& options, std::vector<glm::vec3> electrodes_mm);
  const InsideViewOptions& options() const { return options_; }
  Camera camera(double aspect) const { return make_inside_camera(options_.view, *head_, aspect); }
  /// Sets the renderer's highlight to `deformed`'s contact and returns the style to draw it with.
  const DrawStyle& prepare(HeadRenderer& renderer, const head::HeadMesh& deformed);

 private:
  const head::Head* head_;
  InsideViewOptions options_;
  DrawStyle style_;
  std::vector<glm::vec3> electrodes_mm_;
  std::vector<bool> touched_;
  double sensor_distance_mm_;
};

}  // namespace vl::render
