// Triangular lifters on a circular shell; count = 0 gives a smooth shell.
//
// Each lifter is an isosceles triangle standing on the chord between its two base corners,
// which lie on the shell (the rectangular_lifters convention), with its apex on the centre
// line at `height` from the chord. The sliver between chord and shell is part of the lifter.
#include <millsim/sdk.hpp>
#include <millsim/sdk_liner.hpp>

#include <string>
#include <vector>

namespace {

using millsim::sdk::param;

struct TriangularLifters {
  static constexpr const char* name = "triangular_lifters";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary =
      "N isosceles triangular lifters (height, base width) on a circular shell";
  static constexpr const char* reference = "Datta, Mishra & Rajamani (1999), lifter shape study";

  static constexpr millsim_param_spec params[] = {
      millsim::sdk::lifter_count_param(),
      {"height", "m", "apex height, measured from the chord between the base corners", 0.025, 0.0,
       millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"base_width", "m", "width of the base (chord between the base corners on the shell)", 0.051,
       0.0, millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      millsim::sdk::lifter_offset_param(),
  };

  static std::string build(const double* values, double r, std::vector<millsim_primitive>& out) {
    const int count = static_cast<int>(values[param<TriangularLifters>("count")]);
    const double height = values[param<TriangularLifters>("height")];
    const double base_width = values[param<TriangularLifters>("base_width")];
    const double offset = values[param<TriangularLifters>("offset")];
    if (count == 0) {
      out = millsim::sdk::lifter_ring(r, 0, 0.0, 0.0, {});
      return {};
    }
    millsim::sdk::ChordBase base;
    if (auto why = millsim::sdk::chord_base(r, count, base_width, height, "base_width", base);
        !why.empty())
      return why;
    const double b2 = 0.5 * base_width;
    const double apex_x = base.chord_x - height;
    const int32_t lifter = MILLSIM_SURFACE_LIFTER;
    const std::vector<millsim_primitive> outline = {
        millsim::sdk::segment(base.chord_x, -b2, apex_x, 0.0, lifter),
        millsim::sdk::segment(apex_x, 0.0, base.chord_x, b2, lifter),
    };
    out = millsim::sdk::lifter_ring(r, count, offset, base.half_angle, outline);
    return {};
  }
};

} // namespace

MILLSIM_GEOMETRY(TriangularLifters)
