// Trapezoidal lifters on a circular shell; count = 0 gives a smooth shell.
//
// Each lifter is a symmetric trapezoid standing on the chord between its two base corners,
// which lie on the shell (the rectangular_lifters convention): the base is `base_width` wide,
// the top face `top_width` wide and parallel to the chord at `height` from it. Top and base
// widths are the parametrisation because they are what a liner drawing gives; the face angle
// to the chord follows as atan(2 height / (base_width - top_width)). top_width = base_width
// is a rectangular lifter. The sliver between chord and shell is part of the lifter.
#include <millsim/sdk.hpp>
#include <millsim/sdk_liner.hpp>

#include <string>
#include <vector>

namespace {

using millsim::sdk::param;

struct TrapezoidalLifters {
  static constexpr const char* name = "trapezoidal_lifters";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary =
      "N symmetric trapezoidal lifters (height, base and top widths) on a circular shell";
  static constexpr const char* reference = "Datta, Mishra & Rajamani (1999), lifter shape study";

  static constexpr millsim_param_spec params[] = {
      millsim::sdk::lifter_count_param(),
      {"height", "m", "lifter height, measured from the chord between its base corners", 0.025, 0.0,
       millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"base_width", "m", "width of the base (chord between the base corners on the shell)", 0.051,
       0.0, millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"top_width", "m", "width of the top face, at most base_width", 0.0255, 0.0,
       millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      millsim::sdk::lifter_offset_param(),
  };

  static std::string build(const double* values, double r, std::vector<millsim_primitive>& out) {
    const int count = static_cast<int>(values[param<TrapezoidalLifters>("count")]);
    const double height = values[param<TrapezoidalLifters>("height")];
    const double base_width = values[param<TrapezoidalLifters>("base_width")];
    const double top_width = values[param<TrapezoidalLifters>("top_width")];
    const double offset = values[param<TrapezoidalLifters>("offset")];
    if (count == 0) {
      out = millsim::sdk::lifter_ring(r, 0, 0.0, 0.0, {});
      return {};
    }
    if (top_width > base_width)
      return "top_width must not exceed base_width: the faces would overhang the base";
    millsim::sdk::ChordBase base;
    if (auto why = millsim::sdk::chord_base(r, count, base_width, height, "base_width", base);
        !why.empty())
      return why;
    const double b2 = 0.5 * base_width;
    const double t2 = 0.5 * top_width;
    const double top_x = base.chord_x - height;
    const int32_t lifter = MILLSIM_SURFACE_LIFTER;
    const std::vector<millsim_primitive> outline = {
        millsim::sdk::segment(base.chord_x, -b2, top_x, -t2, lifter),
        millsim::sdk::segment(top_x, -t2, top_x, t2, lifter),
        millsim::sdk::segment(top_x, t2, base.chord_x, b2, lifter),
    };
    out = millsim::sdk::lifter_ring(r, count, offset, base.half_angle, outline);
    return {};
  }
};

} // namespace

MILLSIM_GEOMETRY(TrapezoidalLifters)
