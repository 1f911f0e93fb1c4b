// The `profile` liner: a cross-section read from a CSV file of points, e.g. a measured, worn
// liner, instead of a geometry plugin.
#pragma once

#include <millsim/plugin_api.h>

#include <filesystem>
#include <string_view>
#include <vector>

namespace millsim {

struct LinerProfile {
  std::filesystem::path file;
  std::vector<millsim_primitive> outline; // closed, counter-clockwise, mill frame [m]
  std::vector<int> lines;                 // the file line each primitive starts at
};

// Reads a liner profile for a shell of radius `shell_radius` [m]. The file lists the
// outline's corners, one per row, counter-clockwise round the mill axis:
//     x, y, radius, surface
// x, y [m] in the mill frame (axis at the origin); the piece from this row to the next (the
// last row joins the first) is straight when radius is 0, else the shorter arc of that
// radius [m]: positive turns counter-clockwise (concave seen from the charge, like the
// shell), negative clockwise (convex, like a worn lifter's rounded top); surface is "shell"
// or "lifter". Blank lines and lines starting with # are skipped; a first row
// "x,y,radius,surface" is a header. Throws SceneError naming the file and line unless the
// outline is closed, simple (does not cross itself), counter-clockwise, round the axis and
// inside the shell.
LinerProfile read_liner_profile(const std::filesystem::path& file, double shell_radius);

// The same for the profile's text, `file` naming it in errors.
LinerProfile parse_liner_profile(std::string_view text, const std::filesystem::path& file,
                                 double shell_radius);

} // namespace millsim
