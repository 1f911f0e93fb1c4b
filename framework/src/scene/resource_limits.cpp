#include "scene/resource_limits.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace millsim {

namespace {

struct LimitSpec {
  const char* variable;
  double default_value;
  const char* unit;
};

LimitSpec spec_of(Resource r) {
  switch (r) {
  case Resource::memory:
    return {"MILLSIM_MAX_MEMORY", 4e9, "bytes"};
  case Resource::particle_steps:
    return {"MILLSIM_MAX_PARTICLE_STEPS", 1e12, "particle-steps"};
  case Resource::frames:
    return {"MILLSIM_MAX_FRAMES", 1e4, "frames"};
  case Resource::input_bytes:
    return {"MILLSIM_MAX_INPUT_BYTES", 64e6, "bytes"};
  }
  return {"", 0.0, ""};
}

} // namespace

const char* resource_variable(Resource r) {
  return spec_of(r).variable;
}

double resource_limit(Resource r) {
  const LimitSpec s = spec_of(r);
  const char* text = std::getenv(s.variable);
  if (text == nullptr || *text == '\0') return s.default_value;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v > 0.0) || !std::isfinite(v))
    throw SceneError({std::string("environment ") + s.variable, 0, 0}, s.variable,
                     fmt::format("'{}' is not a positive number of {}", text, s.unit));
  return v;
}

void check_resource(Resource r, double need, const SourcePlace& where, const std::string& key,
                    const std::string& what) {
  const double limit = resource_limit(r);
  if (need <= limit) return;
  const LimitSpec s = spec_of(r);
  throw SceneError(where, key,
                   fmt::format("{} needs about {:.3g} {}, beyond the limit of {:.3g}; raise it "
                               "with the environment variable {} if this is meant",
                               what, need, s.unit, limit, s.variable));
}

} // namespace millsim
