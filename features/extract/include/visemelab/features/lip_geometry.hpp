// Geometric features of a synthetic talker's frame, measured on the head itself
// (docs/formats.md §13, geometry columns):
//   lip_aperture_mm     height of the opening between the lips on the midline
//   lip_width_mm        mouth corner to corner (the lips' extent across the face)
//   lip_protrusion_mm   how far the lips' front lies ahead of the neutral face's
//   lip_area_mm2        area of the opening between the lips, as the camera sees it
//   teeth_visible_mm2   area of teeth seen through the opening
//   tongue_visible_mm2  area of tongue seen through the opening
// Width and protrusion come from the deformed mesh's lip vertices; the other four from an ID
// render through the renderer's EGL path (render/head_renderer.hpp): every material drawn in a
// flat, unlit colour of its own, with the clip's camera narrowed onto the mouth region, so each
// pixel says which part is seen there. Areas are pixels times the square of the region's
// millimetres per pixel at the lips' front (the camera is distant: 18° field of view).
//
// One LipGeometry per thread (it owns an OpenGL context current on the thread that made it).
//   vl::features::LipGeometry g(head, view, 640, 480, roi);
//   std::vector<double> row = g.measure(values);   // values: one per set parameter, set order
#pragma once
#include <memory>
#include <span>
#include <vector>

#include "visemelab/features/visible_features.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/render/camera.hpp"
#include "visemelab/render/image.hpp"

namespace vl::features {

class LipGeometry {
 public:
  LipGeometry(const head::Head& head, render::View view, int width_px, int height_px, const MouthRoi& roi);
  ~LipGeometry();
  LipGeometry(const LipGeometry&) = delete;
  LipGeometry& operator=(const LipGeometry&) = delete;

  /// geometry_column_names() in order, for the head at these parameter values.
  std::vector<double> measure(std::span<const double> values);
  /// The last ID render (the mouth region, one flat colour per material), for pictures.
  const render::Image& last_id_image() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace vl::features
