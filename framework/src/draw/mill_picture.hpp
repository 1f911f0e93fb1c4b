// A picture of the mill's cross-section: the liner (filled steel, lifter faces outlined), the
// balls coloured by speed or by size, a colour legend, a scale bar in metres and a caption.
#pragma once

#include <millsim/plugin_api.h>

#include <cairo.h>

#include <filesystem>
#include <string>
#include <vector>

namespace millsim::render {

enum class ColourBy { speed, size };

struct BallView {
  double x, y;   // centre, lab frame [m]
  double radius; // [m]
  double speed;  // [m/s]
};

struct MillView {
  std::vector<millsim_primitive> liner; // outline in the mill frame [m]
  double shell_radius;                  // [m]
  double mill_angle = 0.0;              // the liner is turned by this [rad], counter-clockwise
  std::vector<BallView> balls;
  ColourBy colour_by = ColourBy::speed;
  double speed_max = 1.0;        // [m/s], top of the speed scale
  std::vector<double> diameters; // the size classes [m], for colouring by size
  std::string caption;           // one line under the picture
};

// Writes the picture as a PNG of `pixels` x `pixels` (the mill) plus a legend column.
// Throws std::runtime_error when the file cannot be written.
// Continues the current Cairo path along one piece of a liner outline (segment, ccw or cw
// arc), in the path's coordinates.
void add_piece(cairo_t* cr, const millsim_primitive& p);

void write_mill_png(const MillView& view, const std::filesystem::path& file, int pixels = 800);

} // namespace millsim::render
