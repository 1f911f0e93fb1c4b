#include "draw/canvas.hpp"

#include <stdexcept>

namespace millsim::render {

Canvas::Canvas(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height),
               &cairo_surface_destroy),
      context_(cairo_create(surface_.get()), &cairo_destroy) {
  cairo_set_source_rgb(cr(), 1, 1, 1);
  cairo_paint(cr());
}

void Canvas::write_png(const std::filesystem::path& file) const {
  cairo_surface_flush(surface_.get());
  std::filesystem::path temporary = file;
  temporary += ".partial.png";
  if (cairo_surface_write_to_png(surface_.get(), temporary.c_str()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write the picture " + file.string());
  std::filesystem::rename(temporary, file);
}

void label(cairo_t* cr, double x, double y, const std::string& text, double size) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

} // namespace millsim::render
