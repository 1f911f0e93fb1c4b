// Round lifters on a circular shell; count = 0 gives a smooth shell.
//
// Each lifter is a circular segment standing on the chord between its two base corners,
// which lie on the shell (the rectangular_lifters convention): an arc through both base
// corners whose highest point is `height` above the chord, on the centre line. Its radius is
// (base_width^2 / 4 + height^2) / (2 height); height = base_width / 2 is a half disc, lower
// ones are flatter segments. Taller ones are refused: their arc would undercut the base. The
// face is one clockwise arc (MILLSIM_ARC_CW), convex seen from the charge. The sliver between
// chord and shell is part of the lifter.
#include <millsim/sdk.hpp>
#include <millsim/sdk_liner.hpp>

#include <string>
#include <vector>

namespace {

using millsim::sdk::param;

struct SemicircularLifters {
  static constexpr const char* name = "semicircular_lifters";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary =
      "N round lifters (circular segments, a half disc at height = base_width / 2) on a shell";
  static constexpr const char* reference = "Datta, Mishra & Rajamani (1999), lifter shape study";

  static constexpr millsim_param_spec params[] = {
      millsim::sdk::lifter_count_param(),
      {"height", "m", "height of the arc's top above the chord, at most base_width / 2", 0.0255,
       0.0, millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"base_width", "m", "width of the base (chord between the base corners on the shell)", 0.051,
       0.0, millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      millsim::sdk::lifter_offset_param(),
  };

  static std::string build(const double* values, double r, std::vector<millsim_primitive>& out) {
    const int count = static_cast<int>(values[param<SemicircularLifters>("count")]);
    const double height = values[param<SemicircularLifters>("height")];
    const double base_width = values[param<SemicircularLifters>("base_width")];
    const double offset = values[param<SemicircularLifters>("offset")];
    if (count == 0) {
      out = millsim::sdk::lifter_ring(r, 0, 0.0, 0.0, {});
      return {};
    }
    const double b2 = 0.5 * base_width;
    if (height > b2 * (1.0 + 1e-12))
      return "height must not exceed base_width / 2 (a half disc): a taller arc would undercut "
             "its base";
    millsim::sdk::ChordBase base;
    if (auto why = millsim::sdk::chord_base(r, count, base_width, height, "base_width", base);
        !why.empty())
      return why;
    const double rho = (b2 * b2 + height * height) / (2.0 * height);
    const double centre_x = base.chord_x - height + rho; // on the centre line, outwards
    const std::vector<millsim_primitive> outline = {
        millsim::sdk::arc_cw(centre_x, 0.0, base.chord_x, -b2, base.chord_x, b2,
                             MILLSIM_SURFACE_LIFTER),
    };
    out = millsim::sdk::lifter_ring(r, count, offset, base.half_angle, outline);
    return {};
  }
};

} // namespace

MILLSIM_GEOMETRY(SemicircularLifters)
