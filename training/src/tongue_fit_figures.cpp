// Tongue-fit figures (tongue_fit_figures.hpp): cairo drawings of the mid-sagittal section.
#include "visemelab/training/tongue_fit_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cairo.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "figure_files.hpp"
#include "tongue_rays.hpp"
#include "tongue_surface_figure.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/head/tongue_model.hpp"

namespace vl::training {
namespace fs = std::filesystem;
namespace {

// The frame (head mm): from behind the pharynx to in front of the lips, chin to nose.
constexpr double kZMin = -105.0, kZMax = 15.0, kYMin = -50.0, kYMax = 35.0;
constexpr double kPxPerMm = 6.0;
constexpr int kMaxRays = 80;  // rays drawn per phoneme (evenly chosen), so the picture stays legible

struct Segment {
  glm::dvec2 a, b;  ///< (z, y)
};

/// The mesh's crossings with the mid-sagittal plane x = 0, for the triangles `keep` accepts.
template <class Keep>
std::vector<Segment> midline_section(std::span<const glm::dvec3> p, std::span<const std::uint32_t> tri, Keep keep) {
  std::vector<Segment> out;
  for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
    if (!keep(t / 3)) continue;
    glm::dvec2 hit[3];
    int n = 0;
    for (int e = 0; e < 3 && n < 2; ++e) {
      const glm::dvec3 a = p[tri[t + static_cast<std::size_t>(e)]], b = p[tri[t + static_cast<std::size_t>((e + 1) % 3)]];
      if ((a.x < 0.0) == (b.x < 0.0)) continue;
      const glm::dvec3 q = a + (b - a) * (a.x / (a.x - b.x));
      hit[n++] = glm::dvec2(q.z, q.y);
    }
    if (n == 2) out.push_back({hit[0], hit[1]});
  }
  return out;
}

class Canvas {
 public:
  explicit Canvas(cairo_t* cr) : cr_(cr) {}
  double px(double z) const { return (z - kZMin) * kPxPerMm; }
  double py(double y) const { return (kYMax - y) * kPxPerMm; }
  void colour(double r, double g, double b, double a = 1.0) { cairo_set_source_rgba(cr_, r, g, b, a); }
  void width(double w) { cairo_set_line_width(cr_, w); }
  void line(const glm::dvec2& a, const glm::dvec2& b) {
    cairo_move_to(cr_, px(a.x), py(a.y));
    cairo_line_to(cr_, px(b.x), py(b.y));
    cairo_stroke(cr_);
  }
  void segments(const std::vector<Segment>& s) {
    for (const Segment& g : s) {
      cairo_move_to(cr_, px(g.a.x), py(g.a.y));
      cairo_line_to(cr_, px(g.b.x), py(g.b.y));
    }
    cairo_stroke(cr_);
  }
  void dot(const glm::dvec2& c, double r) {
    cairo_arc(cr_, px(c.x), py(c.y), r, 0, 2 * 3.14159265358979);
    cairo_fill(cr_);
  }
  void text(double x, double y, const std::string& s, double size = 14) {
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    cairo_move_to(cr_, x, y);
    cairo_show_text(cr_, s.c_str());
  }
  void dash(bool on) {
    const double d[] = {6.0, 4.0};
    cairo_set_dash(cr_, d, on ? 2 : 0, 0);
  }
  cairo_t* cr() { return cr_; }

 private:
  cairo_t* cr_;
};

struct PhonemeDrawing {
  std::vector<Segment> context;               ///< palate, teeth, lips, skin at the fitted values
  std::vector<Segment> before, after;         ///< the model tongue's midline
  std::vector<glm::dvec2> points;             ///< measured, near the midline
  glm::dvec2 origin{0.0};
  std::vector<glm::dvec2> hit_before, hit_after;  ///< per drawn point: its ray's crossing (NaN: missed)
  std::string title, legend;
};

/// Where each point's ray meets the model at `values` (its crossing; NaN where it misses).
std::vector<glm::dvec2> crossings(const head::TongueModel& model, std::span<const double> values, const glm::dvec3& origin,
                                  const std::vector<glm::dvec3>& pts) {
  std::vector<glm::dvec3> p;
  model.evaluate(values, p);
  TongueRays rays(origin, pts);
  std::vector<RayMatch> m;
  rays.match(p, model.triangles(), m);
  std::vector<glm::dvec2> out;
  for (const RayMatch& r : m) {
    const glm::dvec3 q = origin + r.direction * r.model_mm;
    out.push_back(r.hit ? glm::dvec2(q.z, q.y) : glm::dvec2(std::nan(""), std::nan("")));
  }
  return out;
}

void draw(cairo_t* cr, const PhonemeDrawing& d) {
  Canvas c(cr);
  c.colour(1, 1, 1);
  cairo_paint(cr);
  c.width(1.2);
  c.colour(0.55, 0.55, 0.55);
  c.segments(d.context);
  // Rays: thin grey, origin to point.
  c.width(0.5);
  c.colour(0.75, 0.75, 0.75);
  for (const glm::dvec2& q : d.points) c.line(d.origin, q);
  // The model before (dashed orange) and after (solid blue).
  c.width(2.0);
  c.dash(true);
  c.colour(0.90, 0.50, 0.05);
  c.segments(d.before);
  c.dash(false);
  c.colour(0.10, 0.30, 0.85);
  c.segments(d.after);
  // Errors along the rays: point -> crossing.
  c.width(1.6);
  for (std::size_t k = 0; k < d.points.size(); ++k) {
    if (!std::isnan(d.hit_before[k].x)) {
      c.colour(0.90, 0.50, 0.05, 0.8);
      c.line(d.points[k], d.hit_before[k]);
    }
    if (!std::isnan(d.hit_after[k].x)) {
      c.colour(0.85, 0.05, 0.05);
      c.line(d.points[k], d.hit_after[k]);
    }
  }
  c.colour(0, 0, 0);
  for (const glm::dvec2& q : d.points) c.dot(q, 2.2);
  c.colour(0.1, 0.6, 0.1);
  c.dot(d.origin, 4.0);
  c.colour(0, 0, 0);
  c.text(12, 24, d.title, 16);
  c.text(12, 44, d.legend, 12);
  c.text(12, 62, "dashed orange: model before; blue: after; black: data; red: error along the ray after; green: ray origin", 11);
  c.text(12, (kYMax - kYMin) * kPxPerMm - 12, "mid-sagittal section, head mm; front to the right; 10 mm grid ticks", 11);
  c.width(1.0);
  for (double z = -100.0; z <= kZMax; z += 10.0) c.line({z, kYMin}, {z, kYMin + 1.5});
  for (double y = -50.0; y <= kYMax; y += 10.0) c.line({kZMin, y}, {kZMin + 1.5, y});
}

void write_both(const fs::path& base, const PhonemeDrawing& d) {
  const int w = static_cast<int>((kZMax - kZMin) * kPxPerMm), h = static_cast<int>((kYMax - kYMin) * kPxPerMm);
  write_png_and_svg(base, w, h, [&](cairo_t* cr) { draw(cr, d); });
}

}  // namespace

void write_tongue_fit_figures(const fs::path& dir, const head::Head& head, const ParameterSet& set,
                              const std::vector<TongueObservation>& observations, const TongueFitResult& result) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot be created: " + ec.message());
  const head::TongueModel model(head);
  head::HeadMesh mesh = head.neutral();
  for (const PhonemeTongueFit& f : result.phonemes) {
    const auto obs = std::find_if(observations.begin(), observations.end(), [&](const TongueObservation& o) { return o.phoneme == f.phoneme; });
    if (obs == observations.end()) continue;
    const std::vector<double> before = set.targets(f.phoneme);
    const std::vector<double> after = with_fitted_values(before, result.indices, f.after);

    PhonemeDrawing d;
    head.deform(after, mesh);
    std::vector<glm::dvec3> all(mesh.positions_mm.begin(), mesh.positions_mm.end());
    d.context = midline_section(all, mesh.indices, [&](std::size_t t) {
      const head::Material m = mesh.materials[mesh.indices[3 * t]];
      return m != head::Material::Tongue && m != head::Material::EyeWhite && m != head::Material::Iris && m != head::Material::Pupil;
    });
    std::vector<glm::dvec3> p;
    model.evaluate(before, p);
    d.before = midline_section(p, model.triangles(), [](std::size_t) { return true; });
    model.evaluate(after, p);
    d.after = midline_section(p, model.triangles(), [](std::size_t) { return true; });
    std::vector<glm::dvec3> near;
    for (const glm::dvec3& q : obs->points_mm)
      if (std::abs(q.x) <= kFigureMidlineStrip_mm) near.push_back(q);
    if (near.size() > static_cast<std::size_t>(kMaxRays)) {
      std::vector<glm::dvec3> every;
      for (int k = 0; k < kMaxRays; ++k) every.push_back(near[static_cast<std::size_t>(k) * near.size() / kMaxRays]);
      near = every;
    }
    for (const glm::dvec3& q : near) d.points.emplace_back(q.z, q.y);
    d.origin = glm::dvec2(result.origin_mm.z, result.origin_mm.y);
    d.hit_before = crossings(model, before, result.origin_mm, near);
    d.hit_after = crossings(model, after, result.origin_mm, near);
    d.title = "/" + std::string(arpabet(f.phoneme)) + "/  " + obs->source;
    char legend[200];
    std::snprintf(legend, sizeof legend, "RMS %.2f mm before, %.2f mm after; %zu points (those within %.1f mm of the midline drawn); %d iterations",
                  f.rms_before_mm, f.rms_after_mm, f.points, kFigureMidlineStrip_mm, f.iterations);
    d.legend = legend;
    write_both(dir / std::string(arpabet(f.phoneme)), d);
    // 3-D data (points off the midline): the surface picture too.
    if (std::any_of(obs->points_mm.begin(), obs->points_mm.end(), [](const glm::dvec3& q) { return std::abs(q.x) > kFigureMidlineStrip_mm; }))
    {
      std::snprintf(legend, sizeof legend, "RMS %.2f mm before, %.2f mm after; %zu points (those of the left half drawn); %d iterations",
                    f.rms_before_mm, f.rms_after_mm, f.points, f.iterations);
      write_tongue_surface_figure(dir / (std::string(arpabet(f.phoneme)) + "_surface"), model, before, after, result.origin_mm, obs->points_mm,
                                  d.title, legend);
    }
  }
}

}  // namespace vl::training
