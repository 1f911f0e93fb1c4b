// The [uncertain] table of a scene: scene keys whose values nobody measured, each with a
// distribution that `millsim predict` samples. Every other command runs the scene at the
// values its other tables give (the nominal scene).
//
//   [uncertain]
//   "contact.friction" = { uniform = [0.2, 0.4] }     # [lo, hi], in the key's own unit
//   "contact.restitution" = { normal = [0.5, 0.05] }  # [mean, sd], truncated (see below)
//   "contact.friction" = { normal = [0.09, 0.03], within = [0.05, 0.8] }  # and cut to [lo, hi]
//   "liner.shape" = { choice = ["rectangular", "trapezoidal"] }
//   "charge.sizes" = { choice = [[...], [...]] }      # a whole table or array, too
//
// Keys are dotted scene keys (quoted), or nested tables: [uncertain.contact] friction = {...}.
// A normal distribution is truncated to its central 99.9 % (mean +- 3.29 sd), so that the
// values a design can draw form a bounded range that `check` validates end to end; with
// `within = [lo, hi]` it is cut to [lo, hi] as well (a posterior on a bounded prior, a key
// that must stay positive).
#pragma once

#include "scene/scene_error.hpp"

#include <toml++/toml.h>

#include <string>
#include <vector>

namespace millsim {

enum class DistributionKind { uniform, normal, choice };

struct UncertainInput {
  std::string key; // dotted scene key
  DistributionKind kind = DistributionKind::uniform;
  double first = 0.0, second = 0.0; // uniform: lo, hi; normal: mean, sd
  // normal: the cumulative probabilities between which it is drawn (its truncation)
  double lowest_probability = 0.0, highest_probability = 1.0;
  std::vector<std::string> choices; // choice: each value as TOML text
  SourcePlace place;                // of the entry, for messages
};

inline constexpr const char* uncertain_table = "uncertain";
inline constexpr double normal_truncation = 0.001; // probability cut off, half each side

// The inputs in the scene's [uncertain] table, in key order (none: empty). Throws SceneError
// at the entry for a malformed distribution (the scene keys themselves are checked by
// resolving the scene at each input's extremes: see uncertain_extremes).
std::vector<UncertainInput> read_uncertain_inputs(const toml::table& scene, const std::string& source);

// The input's value at design coordinate u in (0, 1), as TOML text for a KEY=VALUE override:
// the inverse of its cumulative distribution.
std::string value_text_at(const UncertainInput& input, double u);

// The values that bound what the input can take (lo and hi; the truncation points; every
// choice), as TOML text.
std::vector<std::string> uncertain_extremes(const UncertainInput& input);

} // namespace millsim
