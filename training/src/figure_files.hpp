// One drawing written twice, as BASE.png and BASE.svg, for the tongue-fit pictures
// (tongue_fit_figures.cpp, tongue_surface_figure.cpp). Internal to vl_training.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include <cairo-svg.h>
#include <cairo.h>

#include "visemelab/common/error.hpp"

namespace vl::training {

/// Calls `draw` on a w x h PNG canvas and on an SVG canvas of the same size. Throws InputError
/// naming a file that cannot be written.
inline void write_png_and_svg(const std::filesystem::path& base, int w, int h, const std::function<void(cairo_t*)>& draw) {
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(img);
  draw(cr);
  cairo_destroy(cr);
  const std::filesystem::path png = base.string() + ".png";
  const cairo_status_t st = cairo_surface_write_to_png(img, png.c_str());
  cairo_surface_destroy(img);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(png.string(), std::string("cannot be written: ") + cairo_status_to_string(st));
  const std::filesystem::path svg = base.string() + ".svg";
  cairo_surface_t* vec = cairo_svg_surface_create(svg.c_str(), w, h);
  cr = cairo_create(vec);
  draw(cr);
  cairo_destroy(cr);
  cairo_surface_finish(vec);
  const cairo_status_t sv = cairo_surface_status(vec);
  cairo_surface_destroy(vec);
  if (sv != CAIRO_STATUS_SUCCESS) throw InputError(svg.string(), std::string("cannot be written: ") + cairo_status_to_string(sv));
}

}  // namespace vl::training
