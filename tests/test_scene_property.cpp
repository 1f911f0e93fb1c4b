// Property test (issue 17): for random scenes that `check` accepts, with every number drawn
// across its whole declared range, a short run exits 0 (with a finite summary) or 3 (a
// numerical blow-up), never anything else. The run-length and memory limits are lowered
// (MILLSIM_MAX_PARTICLE_STEPS, MILLSIM_MAX_MEMORY) so that what check accepts runs in well
// under a second: refusing the rest is the limits' job, which this also exercises.
#include "cli_support.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Draw {
  std::mt19937_64 rng;
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  // Log-uniform over [lo, hi] (lo > 0): every decade of a wide range equally often.
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
};

std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  std::string t = s.str();
  if (t.find_first_of(".en") == std::string::npos) t += ".0";
  return t;
}

// A scene with every host key and the linear law's parameters drawn from their declared
// ranges (README, Scene files; `millsim plugins`).
std::string random_scene(Draw& d) {
  const double diameter = d.log_uniform(1e-3, 1000.0);
  const char* geometries[] = {"rectangular_lifters", "trapezoidal_lifters", "triangular_lifters",
                              "semicircular_lifters"};
  std::string s = "[mill]\n";
  s += "diameter = " + number(diameter) + "\n";
  s += "length = " + number(d.log_uniform(1e-3, 1000.0)) + "\n";
  s += "critical_speed_fraction = " + number(d.uniform(0.0, 3.0)) + "\n";
  s += "[liner]\ngeometry = \"" + std::string(geometries[d.integer(0, 3)]) + "\"\n";
  s += "count = " + std::to_string(d.integer(0, 12)) + "\n";
  s += "[charge]\n";
  s += "filling = " + number(d.uniform(0.0, 0.9)) + "\n";
  s += "sizes = [";
  const int classes = d.integer(1, 3);
  for (int k = 0; k < classes; ++k)
    s += (k ? ", [" : "[") + number(d.log_uniform(1e-5, 0.5 * diameter)) + ", " +
         number(1.0 / classes) + "]";
  s += "]\n";
  s += "density = " + number(d.log_uniform(1.0, 1e5)) + "\n";
  s += "porosity = " + number(d.uniform(0.0, 1.0)) + "\n";
  s += "packing_2d = " + number(d.uniform(0.0, 0.9069)) + "\n";
  s += std::string("inertia = \"") + (d.integer(0, 1) ? "disc" : "sphere") + "\"\n";
  s += "[contact]\n";
  s += "normal_stiffness = " + number(d.log_uniform(1.0, 1e12)) + "\n";
  s += "shear_stiffness = " + number(d.log_uniform(1.0, 1e12)) + "\n";
  s += "restitution = " + number(d.uniform(0.01, 0.99)) + "\n";
  s += "friction = " + number(d.uniform(0.0, 2.0)) + "\n";
  s += "[run]\n";
  s += "time_step = " + number(d.log_uniform(1e-9, 1.0)) + "\n";
  s += "settle_time = " + number(d.log_uniform(1e-6, 1e6)) + "\n";
  s += "settle_revolutions = " + std::to_string(d.integer(0, 3)) + "\n";
  s += "revolutions = " + std::to_string(d.integer(2, 4)) + "\n";
  s += "seed = " + std::to_string(d.integer(0, 1000000)) + "\n";
  return s;
}

bool accepted_by_check(const fs::path& file) {
  try {
    millsim::build_mill(millsim::load_scene(file.string(), {}));
    return true;
  } catch (const millsim::SceneError&) {
    return false;
  }
}

TEST(SceneProperty, EveryCheckedSceneRunsToAFiniteResultOrABlowUp) {
  // Inherited by the millsim runs below.
  setenv("MILLSIM_MAX_PARTICLE_STEPS", "2e6", 1);
  setenv("MILLSIM_MAX_MEMORY", "2e7", 1);
  const fs::path dir = millsim::test::fresh_test_dir("scene_property");
  fs::create_directories(dir);
  Draw d{std::mt19937_64(20261215)};
  int drawn = 0, accepted = 0, finished = 0, blew_up = 0;
  for (; drawn < 4000 && accepted < 10; ++drawn) {
    const std::string text = random_scene(d);
    const fs::path file = dir / "scene.toml";
    std::ofstream(file) << text;
    if (!accepted_by_check(file)) continue;
    ++accepted;
    const fs::path out = dir / ("out" + std::to_string(accepted));
    const auto r = millsim::test::run_millsim(std::string("run ") + file.string() + " --output " +
                                              out.string());
    ASSERT_TRUE(r.code == 0 || r.code == 3) << "exit " << r.code << "\n" << text << r.output;
    if (r.code == 3) {
      ++blew_up;
      EXPECT_FALSE(fs::exists(out / "summary.json")) << text;
      continue;
    }
    ++finished;
    const std::string summary = millsim::test::read_text(out / "summary.json");
    for (const char* key : {"power_kw", "power_kw_ci95", "power_torque_kw", "slice_power_w"})
      EXPECT_TRUE(std::isfinite(millsim::test::json_number(summary, key))) << key << "\n" << text;
    EXPECT_NE(summary.find("\"complete\" : true"), std::string::npos) << summary;
  }
  unsetenv("MILLSIM_MAX_PARTICLE_STEPS");
  unsetenv("MILLSIM_MAX_MEMORY");
  EXPECT_EQ(accepted, 10) << "of " << drawn << " drawn scenes";
  RecordProperty("drawn", drawn);
  RecordProperty("finished", finished);
  RecordProperty("blew_up", blew_up);
  std::printf("scene property: %d drawn, %d accepted by check, %d finished, %d blew up\n", drawn,
              accepted, finished, blew_up);
}

} // namespace
