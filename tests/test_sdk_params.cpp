// The SDK's parameters by name (millsim::sdk::param, found at compile time) and its shared
// rows, as the shipped plugins list them.
#include "plugins/plugin_registry.hpp"

#include <millsim/sdk_params.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <string_view>

namespace millsim {
namespace {

struct ThreeParams {
  static constexpr millsim_param_spec params[] = {
      {"alpha", "1", "first", 1.0, 0.0, 2.0, 0},
      sdk::friction_param(),
      {"gamma", "m", "third", 0.5, 0.0, 1.0, 0},
  };
};
static_assert(sdk::param<ThreeParams>("alpha") == 0);
static_assert(sdk::param<ThreeParams>("friction") == 1);
static_assert(sdk::param<ThreeParams>("gamma") == 2);
// (sdk::param<ThreeParams>("delta") does not compile: consteval reaches its throw.)

bool same_row(const millsim_param_spec& a, const millsim_param_spec& b) {
  return std::string_view(a.name) == b.name && std::string_view(a.unit) == b.unit &&
         std::string_view(a.doc) == b.doc && a.default_value == b.default_value &&
         a.min_value == b.min_value && a.max_value == b.max_value && a.flags == b.flags;
}

// The row of `plugin` named like `row`, compared with it field by field.
void expect_plugin_has_row(PluginRegistry& registry, const char* plugin,
                           const millsim_param_spec& row) {
  const PluginHandle p = registry.load(plugin);
  for (const millsim_param_spec& spec : p->params())
    if (std::string_view(spec.name) == row.name) {
      EXPECT_TRUE(same_row(spec, row)) << plugin << "." << row.name;
      return;
    }
  ADD_FAILURE() << plugin << " has no parameter " << row.name;
}

TEST(SdkParams, ShippedPluginsListTheSharedRows) {
  PluginRegistry registry({MILLSIM_TEST_PLUGIN_DIR});
  for (const char* law : {"linear_spring_dashpot", "hertz_mindlin"}) {
    expect_plugin_has_row(registry, law, sdk::restitution_param());
    expect_plugin_has_row(registry, law, sdk::friction_param());
    expect_plugin_has_row(registry, law, sdk::rolling_friction_param());
    expect_plugin_has_row(registry, law, sdk::clamp_normal_force_param());
  }
  expect_plugin_has_row(registry, "walton_braun", sdk::friction_param());
  for (const char* geometry : {"rectangular_lifters", "semicircular_lifters",
                               "trapezoidal_lifters", "triangular_lifters"}) {
    expect_plugin_has_row(registry, geometry, sdk::lifter_count_param());
    expect_plugin_has_row(registry, geometry, sdk::lifter_offset_param());
  }
}

TEST(SdkParams, RestitutionRowIsFlaggedForCalibration) {
  const millsim_param_spec row = sdk::restitution_param("my doc");
  EXPECT_STREQ(row.doc, "my doc");
  EXPECT_TRUE(row.flags & MILLSIM_PARAM_RESTITUTION);
  EXPECT_TRUE(row.flags & MILLSIM_PARAM_MIN_EXCLUSIVE); // e = 0 has no damping ratio
  EXPECT_EQ(row.max_value, 1.0);
}

} // namespace
} // namespace millsim
