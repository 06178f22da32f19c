#include "plot_canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cmath>
#include <stdexcept>
#include <unistd.h>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"

namespace vl::plot {

Rgb series_colour(std::size_t i) {
  static const Rgb palette[] = {{0.0, 0.447, 0.698}, {0.835, 0.369, 0.0}, {0.0, 0.620, 0.451},
                                {0.800, 0.475, 0.655}, {0.902, 0.624, 0.0}, {0.337, 0.706, 0.914}};
  return palette[i % 6];
}

void set_colour(cairo_t* cr, Rgb c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

namespace {

std::filesystem::path temp_for(const std::filesystem::path& target) {
  return target.string() + ".partial-" + std::to_string(::getpid());
}

void check(cairo_status_t status, const std::filesystem::path& path) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo: " + path.string() + ": " + cairo_status_to_string(status));
}

void paint(cairo_surface_t* surface, double scale, const std::function<void(cairo_t*)>& draw,
           const std::filesystem::path& path) {
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw(cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  check(status, path);
}

}  // namespace

void write_figure(const std::filesystem::path& base, Size size, const std::function<void(cairo_t*)>& draw,
                  double png_scale) {
  {
    const auto target = std::filesystem::path(base.string() + ".png"), temp = temp_for(target);
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(size.width_pt * png_scale)),
                                                    static_cast<int>(std::ceil(size.height_pt * png_scale)));
    paint(s, png_scale, draw, target);
    const cairo_status_t status = cairo_surface_write_to_png(s, temp.c_str());
    cairo_surface_destroy(s);
    check(status, target);
    commit_file(temp, target);
  }
  for (const char* ext : {".svg", ".pdf"}) {
    const auto target = std::filesystem::path(base.string() + ext), temp = temp_for(target);
    cairo_surface_t* s = std::string(ext) == ".svg" ? cairo_svg_surface_create(temp.c_str(), size.width_pt, size.height_pt)
                                                    : cairo_pdf_surface_create(temp.c_str(), size.width_pt, size.height_pt);
    paint(s, 1.0, draw, target);
    cairo_surface_finish(s);
    const cairo_status_t status = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (status != CAIRO_STATUS_SUCCESS) std::filesystem::remove(temp);
    check(status, target);
    commit_file(temp, target);
  }
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size_pt, Align align, bool middle,
          double angle_rad, bool bold) {
  cairo_save(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_pt);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle_rad);
  double dx = 0;
  if (align == Align::Centre) dx = -ext.x_advance / 2;
  if (align == Align::Right) dx = -ext.x_advance;
  const double dy = middle ? size_pt * 0.36 : 0;  // about half the x-height of DejaVu Sans
  cairo_move_to(cr, dx, dy);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

double text_width(cairo_t* cr, const std::string& s, double size_pt, bool bold) {
  cairo_save(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_pt);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  cairo_restore(cr);
  return ext.x_advance;
}

std::string fixed(double v, int decimals) { return std::isnan(v) ? "n/a" : format_fixed(v, decimals); }

}  // namespace vl::plot
