// Labels and captions (caption.hpp), drawn by cairo on a copy of the picture in its 32-bit
// format and copied back.
#include "caption.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include <cairo.h>

namespace vl::tutor {
namespace {

/// The picture as a cairo surface (xRGB32), drawn on, and copied back on destruction.
class Canvas {
 public:
  explicit Canvas(render::Image& image) : image_(image) {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width_px, image.height_px);
    cairo_surface_flush(surface_);
    unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    for (int y = 0; y < image.height_px; ++y)
      for (int x = 0; x < image.width_px; ++x) {
        const std::uint8_t* p = image.pixel(x, y);
        auto* q = reinterpret_cast<std::uint32_t*>(data + y * stride) + x;
        *q = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
      }
    cairo_surface_mark_dirty(surface_);
    cr_ = cairo_create(surface_);
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  }
  ~Canvas() {
    cairo_destroy(cr_);
    cairo_surface_flush(surface_);
    const unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    for (int y = 0; y < image_.height_px; ++y)
      for (int x = 0; x < image_.width_px; ++x) {
        const std::uint32_t q = reinterpret_cast<const std::uint32_t*>(data + y * stride)[x];
        std::uint8_t* p = image_.pixel(x, y);
        p[0] = (q >> 16) & 0xff;
        p[1] = (q >> 8) & 0xff;
        p[2] = q & 0xff;
      }
    cairo_surface_destroy(surface_);
  }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  cairo_t* cr() { return cr_; }

 private:
  render::Image& image_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

double text_width(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

/// Greedy word wrap to at most width_px per line.
std::vector<std::string> wrap(cairo_t* cr, const std::string& text, double width_px) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, line;
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(cr, longer) > width_px) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

void draw_label(render::Image& image, const std::string& text, int x_px, int y_px, double size_px) {
  Canvas canvas(image);
  cairo_t* cr = canvas.cr();
  cairo_set_font_size(cr, size_px);
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  const double pad = 0.3 * size_px;
  cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.6);
  cairo_rectangle(cr, x_px, y_px, text_width(cr, text) + 2 * pad, f.ascent + f.descent + 2 * pad);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_move_to(cr, x_px + pad, y_px + pad + f.ascent);
  cairo_show_text(cr, text.c_str());
}

int draw_caption(render::Image& image, const std::string& text, double size_px) {
  if (text.empty()) return 0;
  Canvas canvas(image);
  cairo_t* cr = canvas.cr();
  cairo_set_font_size(cr, size_px);
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  const double margin = 0.6 * size_px;
  const std::vector<std::string> lines = wrap(cr, text, image.width_px - 2 * margin);
  const double line_px = f.height;
  const int band_px = std::min(image.height_px, static_cast<int>(lines.size() * line_px + 2 * margin));
  cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.7);
  cairo_rectangle(cr, 0, image.height_px - band_px, image.width_px, band_px);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  double y = image.height_px - band_px + margin + f.ascent;
  for (const std::string& line : lines) {
    cairo_move_to(cr, 0.5 * (image.width_px - text_width(cr, line)), y);
    cairo_show_text(cr, line.c_str());
    y += line_px;
  }
  return band_px;
}

}  // namespace vl::tutor
