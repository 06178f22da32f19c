// Text drawn into a tutor picture with cairo: a view's label, and an instruction as a caption
// (wrapped to the picture's width on a dark band at the bottom), for the window and the lesson
// clips alike. Private to vl_tutor.
#pragma once
#include <string>

#include "visemelab/render/image.hpp"

namespace vl::tutor {

/// `text` in white on a dark box with its top-left corner at (x_px, y_px).
void draw_label(render::Image& image, const std::string& text, int x_px, int y_px, double size_px);
/// `text` wrapped into lines that fit the picture, drawn centred on a dark band along the bottom;
/// returns the band's height (0 for empty text).
int draw_caption(render::Image& image, const std::string& text, double size_px);

}  // namespace vl::tutor
