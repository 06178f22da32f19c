// EPG-fit figures (tongue_epg_fit.hpp): per phoneme the natural palatogram beside the synthetic
// ones before and after the fit (seed Figure 12), one PNG.
#include <cstdio>

#include <cairo.h>

#include "visemelab/common/error.hpp"
#include "visemelab/epg/palatogram.hpp"
#include "visemelab/training/tongue_epg_fit.hpp"

namespace vl::training {
namespace fs = std::filesystem;

void write_epg_fit_figures(const fs::path& dir, const EpgFitResult& result) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot be created: " + ec.message());
  constexpr int kLabel_px = 46;
  for (const PhonemeEpgFit& f : result.phonemes) {
    const std::string ph(arpabet(f.phoneme));
    const std::vector<bool>* panels[] = {&f.target, &f.contacts_before, &f.contacts_after};
    char dice_before[64], dice_after[64];
    std::snprintf(dice_before, sizeof dice_before, "synthetic, before (Dice %.2f)", f.dice_before);
    std::snprintf(dice_after, sizeof dice_after, "synthetic, fitted (Dice %.2f)", f.dice_after);
    const std::string labels[] = {"natural (target)", dice_before, dice_after};
    // Each panel is the standard palatogram (vl_epg), drawn to a temporary PNG and pasted.
    std::vector<cairo_surface_t*> images;
    for (int k = 0; k < 3; ++k) {
      const fs::path tmp = dir / (".panel-" + ph + "-" + std::to_string(k) + ".png");
      epg::write_palatogram_png(tmp, result.electrodes, *panels[k]);
      images.push_back(cairo_image_surface_create_from_png(tmp.c_str()));
      fs::remove(tmp);
    }
    const int w = cairo_image_surface_get_width(images[0]), h = cairo_image_surface_get_height(images[0]);
    const int panel_w = std::max(w, 210);
    cairo_surface_t* out = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 3 * panel_w, h + kLabel_px);
    cairo_t* cr = cairo_create(out);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    for (int k = 0; k < 3; ++k) {
      cairo_set_source_surface(cr, images[k], k * panel_w + (panel_w - w) / 2.0, kLabel_px);
      cairo_paint(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_font_size(cr, 12);
      cairo_move_to(cr, k * panel_w + 8, kLabel_px - 8);
      cairo_show_text(cr, labels[k].c_str());
      cairo_surface_destroy(images[k]);
    }
    cairo_set_font_size(cr, 15);
    cairo_move_to(cr, 8, 18);
    cairo_show_text(cr, ("/" + ph + "/  " + f.source).c_str());
    cairo_destroy(cr);
    const fs::path png = dir / (ph + ".png");
    const cairo_status_t st = cairo_surface_write_to_png(out, png.c_str());
    cairo_surface_destroy(out);
    if (st != CAIRO_STATUS_SUCCESS) throw InputError(png.string(), std::string("cannot be written: ") + cairo_status_to_string(st));
  }
}

}  // namespace vl::training
