// Colours of the pictures: a continuous scale for speeds, a palette for ball sizes.
#pragma once

#include <array>
#include <cstddef>

namespace millsim::render {

using Rgb = std::array<double, 3>; // each in [0, 1]

// A perceptually ordered ramp (dark blue, teal, green, yellow, as viridis) at u in [0, 1];
// u outside is clamped.
Rgb speed_colour(double u);

// Distinct colours for size classes, largest first; repeats after eight classes.
Rgb size_colour(std::size_t size_class);

} // namespace millsim::render
