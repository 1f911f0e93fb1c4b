// A Cairo image to draw on, written to PNG atomically; a text label.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <memory>
#include <string>

namespace millsim::render {

class Canvas {
public:
  // A white RGB image of width x height px.
  Canvas(int width, int height);
  cairo_t* cr() const { return context_.get(); }
  // Written beside `file` and renamed over it, so that a reader never sees half a PNG. Throws
  // std::runtime_error naming the file when that fails.
  void write_png(const std::filesystem::path& file) const;

private:
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context_;
};

// `text` at (x, y) px in sans-serif of `size` px.
void label(cairo_t* cr, double x, double y, const std::string& text, double size = 14);

} // namespace millsim::render
