#include "draw/colour_scale.hpp"

#include <algorithm>
#include <cmath>

namespace millsim::render {

Rgb speed_colour(double u) {
  // Stops of matplotlib's viridis at 0, 1/4, 1/2, 3/4, 1, linearly interpolated.
  static constexpr std::array<Rgb, 5> stops = {{{0.267, 0.005, 0.329},
                                                {0.229, 0.322, 0.546},
                                                {0.128, 0.567, 0.551},
                                                {0.369, 0.789, 0.383},
                                                {0.993, 0.906, 0.144}}};
  const double x = std::clamp(u, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(x), stops.size() - 2);
  const double f = x - static_cast<double>(k);
  Rgb c{};
  for (std::size_t i = 0; i < 3; ++i)
    c[i] = (1.0 - f) * stops[k][i] + f * stops[k + 1][i];
  return c;
}

Rgb size_colour(std::size_t size_class) {
  static constexpr std::array<Rgb, 8> palette = {{{0.122, 0.467, 0.706},
                                                  {1.000, 0.498, 0.055},
                                                  {0.173, 0.627, 0.173},
                                                  {0.839, 0.153, 0.157},
                                                  {0.580, 0.404, 0.741},
                                                  {0.549, 0.337, 0.294},
                                                  {0.890, 0.467, 0.761},
                                                  {0.498, 0.498, 0.498}}};
  return palette[size_class % palette.size()];
}

} // namespace millsim::render
