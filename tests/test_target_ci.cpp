// run.target_ci: a run stops after the first measured revolution at which the power's 95 %
// half-width is within the target (and at least target_ci_min_revolutions are measured);
// the revolutions it has are those of the same run without a target.
#include "stats/batch_means.hpp"
#include "run/mill_run.hpp"
#include "output/power_figures.hpp"
#include "run/simulation.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>

namespace millsim {
namespace {

TEST(TargetCi, RunStopsAtTheFirstRevolutionWithinTheTarget) {
  const char* scene = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";
  const SceneSpec full_scene = load_scene(scene, {"run.revolutions=6"});
  const SimulationResult full = simulate(full_scene, build_mill(full_scene));
  ASSERT_EQ(full.revolutions.size(), 6u);

  // Relative half-width after the first n measured revolutions, from the full run.
  auto relative_ci = [&](size_t n) {
    const std::vector<RevolutionRecord> first(full.revolutions.begin(),
                                              full.revolutions.begin() + n);
    const MeanEstimate m = power_figures(first, WarmUp::fixed).dissipation;
    return m.ci95 / std::abs(m.mean);
  };
  const double target = relative_ci(4) * (1.0 + 1e-9);
  size_t expected = target_ci_min_revolutions;
  while (relative_ci(expected) > target)
    ++expected;

  const SceneSpec scene_with_target =
      load_scene(scene, {"run.revolutions=6", fmt::format("run.target_ci={:.17g}", target)});
  const SimulationResult early = simulate(scene_with_target, build_mill(scene_with_target));
  EXPECT_TRUE(early.complete);
  ASSERT_EQ(early.revolutions.size(), expected);
  for (size_t k = 0; k < expected; ++k)
    EXPECT_EQ(early.revolutions[k].energy.dissipated_total(),
              full.revolutions[k].energy.dissipated_total());
  EXPECT_LE(early.power.dissipation.ci95, target * std::abs(early.power.dissipation.mean));
}

} // namespace
} // namespace millsim
