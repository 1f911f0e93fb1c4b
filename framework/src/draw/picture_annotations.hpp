// What a picture carries besides the mill: the colour legend, a scale bar and a caption.
#pragma once

#include "draw/mill_picture.hpp"

#include <cairo.h>

namespace millsim::render {

// The legend of the balls' colours in the column x in [left, left + width] px.
void draw_legend(cairo_t* cr, const MillView& view, double left, double top, double width);

// A bar of a round length in metres, about a fifth of the mill diameter long, drawn at
// (left, baseline) px with `pixels_per_metre`.
void draw_scale_bar(cairo_t* cr, double pixels_per_metre, double shell_radius, double left,
                    double baseline);

void draw_caption(cairo_t* cr, const std::string& text, double left, double baseline);

} // namespace millsim::render
