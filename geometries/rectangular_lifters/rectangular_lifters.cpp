// Rectangular lifters on a circular shell; count = 0 gives a smooth shell.
//
// Each lifter is a width x height rectangle standing on the chord between its two base
// corners, which lie on the shell (as on a flat facet of a polygonal shell): the side faces
// are perpendicular to that chord and `height` is measured from it. The sliver between chord
// and shell is part of the lifter, so at its centre line a lifter stands
// height + r (1 - cos(asin(width / 2r))) above the shell.
#include <millsim/sdk.hpp>
#include <millsim/sdk_liner.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace {

using millsim::sdk::param;

struct RectangularLifters {
  static constexpr const char* name = "rectangular_lifters";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary =
      "N rectangular lifters of given height and width on a circular shell (count 0: smooth)";
  static constexpr const char* reference = "Datta, Mishra & Rajamani (1999), Table 2";

  static constexpr millsim_param_spec params[] = {
      millsim::sdk::lifter_count_param(),
      {"height", "m", "lifter height, measured from the chord between its base corners", 0.00635,
       0.0, millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"width", "m", "lifter width (chord between its base corners)", 0.1016, 0.0,
       millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      millsim::sdk::lifter_offset_param(),
  };

  static std::string build(const double* values, double r, std::vector<millsim_primitive>& out) {
    const int count = static_cast<int>(values[param<RectangularLifters>("count")]);
    const double height = values[param<RectangularLifters>("height")];
    const double width = values[param<RectangularLifters>("width")];
    const double offset = values[param<RectangularLifters>("offset")];
    if (count == 0) {
      out = millsim::sdk::lifter_ring(r, 0, 0.0, 0.0, {});
      return {};
    }
    millsim::sdk::ChordBase base;
    if (auto why = millsim::sdk::chord_base(r, count, width, height, "width", base); !why.empty())
      return why;
    const double chord_x = base.chord_x;
    const double top_x = chord_x - height;
    const double w2 = 0.5 * width;
    const int32_t lifter = MILLSIM_SURFACE_LIFTER;
    const std::vector<millsim_primitive> outline = {
        millsim::sdk::segment(chord_x, -w2, top_x, -w2, lifter),
        millsim::sdk::segment(top_x, -w2, top_x, w2, lifter),
        millsim::sdk::segment(top_x, w2, chord_x, w2, lifter),
    };
    out = millsim::sdk::lifter_ring(r, count, offset, base.half_angle, outline);
    return {};
  }
};

} // namespace

MILLSIM_GEOMETRY(RectangularLifters)
