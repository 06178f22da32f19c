// The surface picture of a tongue fit (tongue_fit_figures.hpp; seed Figure 10): the model tongue
// before and after the fit, shaded, seen from above, in front and to the left, with each measured
// point of the near (left, x < 0) half and its error vector, from the point to where its ray meets
// the model. Drawn with cairo by the painter's algorithm (triangles far to near, back faces
// culled, Lambert shading with the light at the eye): a picture to look at, not a renderer.
#include "tongue_surface_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <cairo.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "figure_files.hpp"
#include "tongue_rays.hpp"
#include "visemelab/common/error.hpp"

namespace vl::training {
namespace fs = std::filesystem;
namespace {

constexpr double kPxPerMm = 6.0;
constexpr double kPanel_mm = 95.0;      // each panel's width and height
constexpr double kAfterScale = 5.0;     // after the fit the errors are ~0.2 mm: drawn 5x longer
constexpr int kTitle_px = 70;

/// An orthographic view from direction `eye` (unit, from the tongue towards the viewer).
struct View {
  glm::dvec3 right, up, eye, centre;
  glm::dvec2 at(const glm::dvec3& p) const { return {glm::dot(p - centre, right), glm::dot(p - centre, up)}; }
  double depth(const glm::dvec3& p) const { return glm::dot(p - centre, eye); }  // larger: nearer
};

View oblique_view(const glm::dvec3& centre) {
  View v;
  v.eye = glm::normalize(glm::dvec3(-0.75, 0.9, 0.55));  // left (x < 0), above, in front (+z)
  v.right = glm::normalize(glm::cross(glm::dvec3(0.0, 1.0, 0.0), v.eye));
  v.up = glm::cross(v.eye, v.right);
  v.centre = centre;
  return v;
}

struct Panel {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> points;             ///< measured, the near half
  std::vector<glm::dvec3> crossings;          ///< per point; NaN where its ray misses
  std::vector<bool> visible;                  ///< the met triangle faces the viewer
  double scale = 1.0;
  std::string label;
};

void draw_panel(cairo_t* cr, const Panel& p, const std::vector<std::uint32_t>& tri, const View& v, double x0, double y0) {
  const auto px = [&](const glm::dvec3& q) {
    const glm::dvec2 s = v.at(q);
    return glm::dvec2(x0 + (0.5 * kPanel_mm + s.x) * kPxPerMm, y0 + (0.5 * kPanel_mm - s.y) * kPxPerMm);
  };
  std::vector<std::size_t> order(tri.size() / 3);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> depth(order.size());
  for (std::size_t t = 0; t < order.size(); ++t)
    depth[t] = v.depth((p.positions[tri[3 * t]] + p.positions[tri[3 * t + 1]] + p.positions[tri[3 * t + 2]]) / 3.0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  for (std::size_t t : order) {
    const glm::dvec3 &a = p.positions[tri[3 * t]], &b = p.positions[tri[3 * t + 1]], &c = p.positions[tri[3 * t + 2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    if (len == 0.0) continue;
    const double facing = glm::dot(n / len, v.eye);
    if (facing <= 0.0) continue;  // back face
    const double shade = 0.35 + 0.6 * facing;
    cairo_set_source_rgb(cr, 0.86 * shade, 0.45 * shade, 0.47 * shade);
    const glm::dvec2 pa = px(a), pb = px(b), pc = px(c);
    cairo_move_to(cr, pa.x, pa.y);
    cairo_line_to(cr, pb.x, pb.y);
    cairo_line_to(cr, pc.x, pc.y);
    cairo_close_path(cr);
    cairo_fill_preserve(cr);
    cairo_set_line_width(cr, 0.3);
    cairo_stroke(cr);  // the same colour: closes the hairline gaps between triangles
  }
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    if (!p.visible[k] || std::isnan(p.crossings[k].x)) continue;
    const glm::dvec3 tip = p.points[k] + p.scale * (p.crossings[k] - p.points[k]);
    const glm::dvec2 a = px(p.points[k]), b = px(tip);
    cairo_set_source_rgb(cr, 0.95, 0.95, 0.2);
    cairo_set_line_width(cr, 1.4);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    cairo_arc(cr, a.x, a.y, 1.6, 0, 2 * 3.14159265358979);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  cairo_move_to(cr, x0 + 10, y0 + 18);
  cairo_show_text(cr, p.label.c_str());
}

Panel panel(const head::TongueModel& model, std::span<const double> values, const glm::dvec3& origin,
            const std::vector<glm::dvec3>& near, const View& v, double scale, const std::string& label) {
  Panel p;
  model.evaluate(values, p.positions);
  p.points = near;
  p.scale = scale;
  p.label = label;
  TongueRays rays(origin, near);
  std::vector<RayMatch> m;
  rays.match(p.positions, model.triangles(), m);
  const std::vector<std::uint32_t>& tri = model.triangles();
  for (const RayMatch& r : m) {
    p.crossings.push_back(r.hit ? origin + r.direction * r.model_mm : glm::dvec3(std::nan("")));
    bool faces = false;
    if (r.hit) {
      const glm::dvec3 &a = p.positions[tri[3 * r.triangle]], &b = p.positions[tri[3 * r.triangle + 1]],
                       &c = p.positions[tri[3 * r.triangle + 2]];
      faces = glm::dot(glm::cross(b - a, c - a), v.eye) > 0.0;
    }
    p.visible.push_back(faces);
  }
  return p;
}

}  // namespace

void write_tongue_surface_figure(const fs::path& base, const head::TongueModel& model, std::span<const double> before,
                                 std::span<const double> after, const glm::dvec3& origin, const std::vector<glm::dvec3>& points,
                                 const std::string& title, const std::string& legend) {
  std::vector<glm::dvec3> p;
  model.evaluate(after, p);
  glm::dvec3 centre(0.0);
  for (const glm::dvec3& q : p) centre += q;
  const View v = oblique_view(centre / static_cast<double>(p.size()));
  std::vector<glm::dvec3> near;
  for (const glm::dvec3& q : points)
    if (q.x < 0.0) near.push_back(q);
  const Panel a = panel(model, before, origin, near, v, 1.0, "before: the set's target; error vectors true length");
  char after_label[120];
  std::snprintf(after_label, sizeof after_label, "after the fit; error vectors drawn %.0fx", kAfterScale);
  const Panel b = panel(model, after, origin, near, v, kAfterScale, after_label);
  const int w = static_cast<int>(2 * kPanel_mm * kPxPerMm), h = static_cast<int>(kPanel_mm * kPxPerMm) + kTitle_px;
  const auto draw = [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 0.2, 0.22, 0.26);
    cairo_paint(cr);
    draw_panel(cr, a, model.triangles(), v, 0.0, kTitle_px);
    draw_panel(cr, b, model.triangles(), v, kPanel_mm * kPxPerMm, kTitle_px);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 16);
    cairo_move_to(cr, 12, 24);
    cairo_show_text(cr, title.c_str());
    cairo_set_font_size(cr, 12);
    cairo_move_to(cr, 12, 44);
    cairo_show_text(cr, legend.c_str());
    cairo_move_to(cr, 12, 62);
    cairo_show_text(cr, "seen from above, in front and to the left; black: measured points of the left half; yellow: error along the ray to the model");
  };
  write_png_and_svg(base, w, h, draw);
}

}  // namespace vl::training
