// Private to vl_analysis: one drawing routine rendered by cairo to PNG, SVG and PDF, each
// written atomically, plus the few text and colour helpers the plots share.
#pragma once
#include <cairo.h>

#include <filesystem>
#include <functional>
#include <string>

namespace vl::plot {

struct Size {
  double width_pt = 0, height_pt = 0;
};

struct Rgb {
  double r, g, b;
};

/// Colour of series i (a colour-blind-safe palette, Okabe & Ito 2008).
Rgb series_colour(std::size_t i);
void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0);

/// Draws `draw` onto <base>.png (at `png_scale` pixels per point), <base>.svg and <base>.pdf.
void write_figure(const std::filesystem::path& base, Size size, const std::function<void(cairo_t*)>& draw,
                  double png_scale = 2.0);

enum class Align { Left, Centre, Right };
/// Text with its baseline at y (or vertically centred on y with `middle`), rotated by angle_rad
/// about the anchor.
void text(cairo_t* cr, double x, double y, const std::string& s, double size_pt, Align align = Align::Left,
          bool middle = false, double angle_rad = 0.0, bool bold = false);
double text_width(cairo_t* cr, const std::string& s, double size_pt, bool bold = false);

/// "0.689", "-0.10", "n/a" for NaN.
std::string fixed(double v, int decimals = 3);

}  // namespace vl::plot
