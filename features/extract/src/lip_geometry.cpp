#include "visemelab/features/lip_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/mat4x4.hpp>

#include "visemelab/render/appearance.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"

namespace vl::features {
namespace {

using head::Material;

// Flat colours of the ID render; classes are read back by the nearest colour, so the blends
// where a triangle spans two materials go to the nearer one.
constexpr std::array<std::pair<Material, std::array<float, 3>>, 7> kIdColours = {{
    {Material::Skin, {0.0f, 0.0f, 1.0f}},
    {Material::Lips, {1.0f, 0.0f, 0.0f}},
    {Material::Teeth, {1.0f, 1.0f, 1.0f}},
    {Material::Tongue, {0.0f, 1.0f, 0.0f}},
    {Material::Cavity, {0.0f, 0.0f, 0.0f}},
    {Material::Gums, {1.0f, 1.0f, 0.0f}},
    {Material::Palate, {1.0f, 0.0f, 1.0f}},
}};

render::Appearance id_appearance() {
  render::Appearance a = render::default_appearance();
  for (auto& m : a.materials) m = {{0.0f, 0.0f, 1.0f}, 0.0f, 1.0f};  // eyes and the rest: as skin
  for (const auto& [m, c] : kIdColours) a.material(m) = {{c[0], c[1], c[2]}, 0.0f, 1.0f};
  a.key.colour = a.fill.colour = glm::vec3(0.0f);
  a.ambient = glm::vec3(1.0f);
  a.interior_depth_mm = 1e9f;  // no darkening with depth
  a.background_srgb = {0.0f, 0.0f, 1.0f};  // as skin: never counted as opening
  return a;
}

Material classify(const std::uint8_t* p) {
  Material best = Material::Skin;
  int best_d = std::numeric_limits<int>::max();
  for (const auto& [m, c] : kIdColours) {
    const int dr = p[0] - static_cast<int>(c[0] * 255), dg = p[1] - static_cast<int>(c[1] * 255),
              db = p[2] - static_cast<int>(c[2] * 255);
    const int d = dr * dr + dg * dg + db * db;
    if (d < best_d) best_d = d, best = m;
  }
  return best;
}

// The part of the mesh the narrowed camera can see: the triangles with a corner (at rest) inside
// the region widened by a quarter on each side (so that what the jaw and lips move into the
// region is drawn) and no deeper than kDepth_mm behind the lips' front (the tongue's dorsum, seen
// through an open mouth, lies within 40 mm; the cheeks at the region's corners within 30). What
// lies deeper (the pharynx, the velum, the back of the palate: as dark as the cavity in the
// picture) shows as background, which counts as face, not opening. Drawing
// only these keeps the ID render cheap: llvmpipe's cost is per triangle (its setup), not in the
// region's few thousand pixels, and the whole head has 62,000 triangles.
constexpr float kDepth_mm = 45.0f;
struct Crop {
  std::vector<std::uint32_t> vertices;  ///< full-mesh index of each kept vertex
  head::HeadMesh mesh;                  ///< kept triangles, re-indexed
};

Crop crop_to(const head::HeadMesh& full, const glm::mat4& clip_from_head) {
  float front = std::numeric_limits<float>::lowest();
  for (std::size_t i = 0; i < full.positions_mm.size(); ++i)
    if (full.materials[i] == Material::Lips) front = std::max(front, full.positions_mm[i].z);
  std::vector<bool> near(full.positions_mm.size());
  for (std::size_t i = 0; i < near.size(); ++i) {
    const glm::vec4 c = clip_from_head * glm::vec4(full.positions_mm[i], 1.0f);
    near[i] = c.w > 0 && std::abs(c.x / c.w) <= 1.5f && std::abs(c.y / c.w) <= 1.5f &&
              full.positions_mm[i].z > front - kDepth_mm;
  }
  Crop crop;
  std::vector<std::uint32_t> slot(full.positions_mm.size(), std::numeric_limits<std::uint32_t>::max());
  for (std::size_t t = 0; t + 2 < full.indices.size(); t += 3) {
    const std::uint32_t* v = &full.indices[t];
    if (!near[v[0]] && !near[v[1]] && !near[v[2]]) continue;
    for (int k = 0; k < 3; ++k) {
      if (slot[v[k]] == std::numeric_limits<std::uint32_t>::max()) {
        slot[v[k]] = static_cast<std::uint32_t>(crop.vertices.size());
        crop.vertices.push_back(v[k]);
      }
      crop.mesh.indices.push_back(slot[v[k]]);
    }
  }
  for (std::uint32_t i : crop.vertices) {
    crop.mesh.positions_mm.push_back(full.positions_mm[i]);
    crop.mesh.normals.push_back(full.normals[i]);
    crop.mesh.materials.push_back(full.materials[i]);
  }
  return crop;
}

render::Camera narrowed_camera(const head::Head& h, render::View view, int width_px, int height_px, const MouthRoi& roi) {
  render::FaceLandmarks marks{h.mouth_centre_mm(), h.eye_centre_mm(false), h.eye_centre_mm(true)};
  render::Camera camera = render::make_camera(view, marks, static_cast<double>(width_px) / height_px);
  // Clip-space x, y mapped so that the region's NDC box fills [-1, 1] (a matrix on homogeneous
  // clip coordinates, so the offset scales with w).
  const double nx0 = 2.0 * roi.x_px / width_px - 1.0, nx1 = 2.0 * (roi.x_px + roi.width_px) / width_px - 1.0;
  const double ny0 = 1.0 - 2.0 * (roi.y_px + roi.height_px) / height_px, ny1 = 1.0 - 2.0 * roi.y_px / height_px;
  const double sx = 2.0 / (nx1 - nx0), sy = 2.0 / (ny1 - ny0);
  glm::mat4 narrow(1.0f);
  narrow[0][0] = static_cast<float>(sx);
  narrow[1][1] = static_cast<float>(sy);
  narrow[3][0] = static_cast<float>(-sx * 0.5 * (nx0 + nx1));
  narrow[3][1] = static_cast<float>(-sy * 0.5 * (ny0 + ny1));
  camera.projection = narrow * camera.projection;
  return camera;
}

}  // namespace

struct LipGeometry::Impl {
  const head::Head& head;
  render::OffscreenContext context;  // before every GL object below
  head::HeadMesh mesh;
  render::Camera camera;
  Crop crop;
  render::HeadRenderer renderer;
  render::FrameTarget target;
  double mm_per_px = 0.0;
  int midline_x_px = 0;  ///< the column of the head's midline in the ID render
  float neutral_front_z_mm = 0.0f;
  std::vector<std::uint32_t> lip_vertices;
  render::Image image;

  Impl(const head::Head& h, render::View view, int width_px, int height_px, const MouthRoi& roi)
      : head(h),
        mesh(h.neutral()),
        camera(narrowed_camera(h, view, width_px, height_px, roi)),
        crop(crop_to(mesh, camera.projection * camera.view)),
        renderer(crop.mesh, id_appearance()),
        target(roi.width_px, roi.height_px, 1) {
    renderer.set_mouth_centre(h.mouth_centre_mm());
    float front = std::numeric_limits<float>::lowest();
    for (std::uint32_t i = 0; i < mesh.positions_mm.size(); ++i)
      if (mesh.materials[i] == Material::Lips) {
        lip_vertices.push_back(i);
        front = std::max(front, mesh.positions_mm[i].z);
      }
    neutral_front_z_mm = front;
    // Millimetres per pixel at the lips' front: two points 10 mm apart across the face, projected.
    const glm::mat4 m = camera.projection * camera.view;
    const glm::vec3 c = h.mouth_centre_mm();
    auto px = [&](float x) {
      const glm::vec4 p = m * glm::vec4(x, c.y, front, 1.0f);
      return (p.x / p.w * 0.5 + 0.5) * roi.width_px;
    };
    mm_per_px = 10.0 / std::abs(px(5.0f) - px(-5.0f));
    midline_x_px = std::clamp(static_cast<int>(px(0.0f)), 0, roi.width_px - 1);
  }

  std::vector<double> measure(std::span<const double> values) {
    context.make_current();  // a thread may hold one of these per talker
    head.deform(values, mesh);
    float x_lo = std::numeric_limits<float>::max(), x_hi = std::numeric_limits<float>::lowest();
    float front = std::numeric_limits<float>::lowest();
    for (std::uint32_t i : lip_vertices) {
      const glm::vec3& p = mesh.positions_mm[i];
      x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x), front = std::max(front, p.z);
    }
    for (std::size_t k = 0; k < crop.vertices.size(); ++k) {
      crop.mesh.positions_mm[k] = mesh.positions_mm[crop.vertices[k]];
      crop.mesh.normals[k] = mesh.normals[crop.vertices[k]];
    }
    renderer.update(crop.mesh);
    target.bind();
    renderer.draw(camera, target.width_px(), target.height_px());
    target.read(image);
    std::size_t opening = 0, teeth = 0, tongue = 0, aperture_px = 0;
    for (int y = 0; y < image.height_px; ++y)
      for (int x = 0; x < image.width_px; ++x) {
        const Material m = classify(image.pixel(x, y));
        if (m == Material::Skin || m == Material::Lips) continue;
        ++opening;
        teeth += m == Material::Teeth;
        tongue += m == Material::Tongue;
        aperture_px += x == midline_x_px;
      }
    const double a = mm_per_px * mm_per_px;
    return {static_cast<double>(aperture_px) * mm_per_px, static_cast<double>(x_hi - x_lo),
            static_cast<double>(front - neutral_front_z_mm), static_cast<double>(opening) * a,
            static_cast<double>(teeth) * a, static_cast<double>(tongue) * a};
  }
};

LipGeometry::LipGeometry(const head::Head& head, render::View view, int width_px, int height_px, const MouthRoi& roi)
    : impl_(std::make_unique<Impl>(head, view, width_px, height_px, roi)) {}
LipGeometry::~LipGeometry() = default;
std::vector<double> LipGeometry::measure(std::span<const double> values) { return impl_->measure(values); }
const render::Image& LipGeometry::last_id_image() const { return impl_->image; }

}  // namespace vl::features
