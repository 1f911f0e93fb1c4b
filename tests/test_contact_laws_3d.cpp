// Contact laws in 3D (ABI 1.2): a 3D contact whose vectors lie along one in-plane direction
// gives the 2D law's numbers; the host's turning of tangent-vector history; the refusal of
// laws without 3D contacts; `millsim plugins` on 3D.
#include "cli_support.hpp"
#include "test_support.hpp"

#include <millsim/sdk_contact.hpp>
#include <millsim/sdk_vec3.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace millsim::test {
namespace {

using sdk::Vec3;

// What one contact's evaluate wrote, 2D or 3D (3D vectors reduced by the caller).
struct Outputs {
  double force_normal, force_tangential, torque_rolling;
  double work_normal, work_tangential, work_slip;
};

// One contact's inputs in 2D terms.
struct State {
  double overlap, overlap_rate, tangential_velocity, relative_spin, r_eff, m_eff;
};

Outputs evaluate_2d(const ContactModel& law, const State& s, double dt, double* history) {
  Outputs o{};
  millsim_contact_batch b{1,
                          dt,
                          &s.overlap,
                          &s.overlap_rate,
                          &s.tangential_velocity,
                          &s.relative_spin,
                          &s.r_eff,
                          &s.m_eff,
                          history,
                          law.history_width(),
                          &o.force_normal,
                          &o.force_tangential,
                          &o.torque_rolling,
                          &o.work_normal,
                          &o.work_tangential,
                          &o.work_slip};
  law.evaluate(b);
  return o;
}

// What a 3D evaluate wrote for one contact.
struct Outputs3d {
  double force_normal;
  Vec3 force_tangential, torque_rolling;
  double work_normal, work_tangential, work_slip;
};

// The 2D state as a 3D contact with normal n, tangent t (unit, normal to n) and rolling
// axis w = n x t (z in 2D), plus a twisting spin `twist` about n.
Outputs3d evaluate_3d(const ContactModel& law, const State& s, const Vec3& n, const Vec3& t,
                      double twist, double dt, double* history) {
  const Vec3 w = sdk::cross(n, t);
  std::array<double, 3> normal{}, velocity{}, spin{}, force{}, torque{};
  n.store(normal.data());
  (s.tangential_velocity * t).store(velocity.data());
  (s.relative_spin * w + twist * n).store(spin.data());
  Outputs3d o{};
  millsim_contact_batch_3d b{1,
                             dt,
                             &s.overlap,
                             &s.overlap_rate,
                             normal.data(),
                             velocity.data(),
                             spin.data(),
                             &s.r_eff,
                             &s.m_eff,
                             history,
                             law.history_width_3d(),
                             &o.force_normal,
                             force.data(),
                             torque.data(),
                             &o.work_normal,
                             &o.work_tangential,
                             &o.work_slip};
  law.evaluate_3d(b);
  o.force_tangential = Vec3::load(force.data());
  o.torque_rolling = Vec3::load(torque.data());
  return o;
}

// A contact that loads, sticks, slides both ways and unloads, with spin both ways: every
// branch of the law (Coulomb cut of the spring, cap on the dashpot, rolling torque and its
// stopping cap, the clamp) is taken along the way.
std::vector<State> contact_history(double depth, double m_eff, double r_eff) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<State> states;
  const int steps = 400;
  for (int k = 0; k < steps; ++k) {
    const double phase = std::numbers::pi * k / (steps - 1);
    const double overlap = depth * (std::sin(phase) + 0.005);
    const double rate = depth * std::cos(phase) * std::numbers::pi / (steps * 1e-5);
    // Stretches of steady sliding one way, then the other, with noise; near zero now and then.
    const double v_t = k % 13 == 0 ? 1e-4 * u(rng) : (k % 97 < 48 ? 1.0 : -0.8) + 0.1 * u(rng);
    const double spin = k % 11 == 0 ? 1e-3 * u(rng) : (k % 61 < 30 ? 20.0 : -15.0) + u(rng);
    states.push_back({overlap, rate, v_t, spin, r_eff, m_eff});
  }
  return states;
}

// Runs the same contact through the 2D evaluate and the 3D one in the frame (n, t) and checks
// every output against the 2D one: exactly when `exact`, else to `tolerance` of its scale.
void expect_2d_numbers(const ContactModel& law, const Vec3& n, const Vec3& t, double twist,
                       bool exact, double tolerance = 0.0) {
  const double dt = 1e-5;
  const Vec3 w = sdk::cross(n, t);
  std::vector<double> history_2d(law.history_width(), 0.0);
  std::vector<double> history_3d(law.history_width_3d(), 0.0);
  int sliding = 0;
  // Deep enough for forces of order 100 N: the Hertz law is far stiffer at small overlaps.
  const double depth = law.plugin().name() == "hertz_mindlin" ? 2e-6 : 2e-4; // [m]
  int step = 0;
  for (const State& s : contact_history(depth, 0.13, 0.01)) {
    ++step;
    const Outputs a = evaluate_2d(law, s, dt, history_2d.data());
    const Outputs3d b = evaluate_3d(law, s, n, t, twist, dt, history_3d.data());
    const Outputs3d expected{a.force_normal,  a.force_tangential * t, a.torque_rolling * w,
                             a.work_normal,   a.work_tangential,      a.work_slip};
    if (a.force_normal > 0.0 && std::abs(a.force_tangential) >= 0.999 * 0.4 * a.force_normal)
      ++sliding; // at the Coulomb cap (friction 0.4)
    const auto check = [&](double got, double want, double scale, const char* what) {
      if (exact)
        EXPECT_EQ(got, want) << what << " at step " << step;
      else
        EXPECT_NEAR(got, want, tolerance * scale) << what << " at step " << step;
    };
    const double f_scale = std::max(std::abs(a.force_normal), std::abs(a.force_tangential)) + 1e-300;
    // The rolling part of the spin is what is left after removing the twist, so it carries
    // the round-off of the twist; the stopping cap turns that into torque.
    const double t_scale = f_scale * s.r_eff +
                           sdk::min_spin_inertia_factor * s.m_eff * s.r_eff * s.r_eff *
                               std::abs(twist) / dt;
    const double w_scale = f_scale * 1e-6;
    check(b.force_normal, expected.force_normal, f_scale, "F_n");
    for (int k = 0; k < 3; ++k) {
      const double* got_f = &b.force_tangential.x;
      const double* want_f = &expected.force_tangential.x;
      const double* got_t = &b.torque_rolling.x;
      const double* want_t = &expected.torque_rolling.x;
      check(got_f[k], want_f[k], f_scale, "F_t");
      check(got_t[k], want_t[k], t_scale, "rolling torque");
    }
    check(b.work_normal, expected.work_normal, w_scale + std::abs(a.work_normal),
          "normal damping work");
    check(b.work_tangential, expected.work_tangential, w_scale + std::abs(a.work_tangential),
          "tangential damping work");
    check(b.work_slip, expected.work_slip, w_scale + std::abs(a.work_slip), "friction slip work");
    // The history is the 2D one: the shear displacement along t, then the scalars.
    check(history_3d[0], history_2d[0] * t.x, 1e-4, "xi_x");
    check(history_3d[1], history_2d[0] * t.y, 1e-4, "xi_y");
    check(history_3d[2], history_2d[0] * t.z, 1e-4, "xi_z");
    for (size_t h = 1; h < history_2d.size(); ++h)
      check(history_3d[h + 2], history_2d[h], std::abs(history_2d[h]), "scalar history");
  }
  EXPECT_GT(sliding, 50); // the Coulomb branch was taken often
}

// Every shipped law with restitution, friction and (where declared) rolling friction set:
// each has the shear displacement first, in 2D one scalar, in 3D a tangent vector, and its
// other slots as scalars after it in the same order.
std::vector<std::shared_ptr<const ContactModel>> shipped_laws(double clamp) {
  std::vector<std::shared_ptr<const ContactModel>> laws;
  for (const char* name : {"linear_spring_dashpot", "hertz_mindlin", "walton_braun"}) {
    const PluginHandle plugin = registry().load(name, MILLSIM_KIND_CONTACT_LAW);
    laws.push_back(std::make_shared<ContactModel>(
        plugin, law_values(*plugin, {{"restitution", 0.5},
                                     {"friction", 0.4},
                                     {"rolling_friction", 0.1},
                                     {"clamp_normal_force", clamp}})));
  }
  return laws;
}

TEST(ContactLaws3d, ShippedLawsAlongACoordinateAxisGiveThe2dNumbersExactly) {
  for (const double clamp : {0.0, 1.0}) {
    for (const auto& law : shipped_laws(clamp)) {
      SCOPED_TRACE(std::string(law->plugin().name()));
      ASSERT_TRUE(law->has_3d());
      ASSERT_EQ(law->history_width_3d(), law->history_width() + 2);
      // t = z x n: n = x gives t = y, n = -y gives t = x.
      expect_2d_numbers(*law, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.0, true);
      expect_2d_numbers(*law, {0.0, -1.0, 0.0}, {1.0, 0.0, 0.0}, 0.0, true);
    }
  }
}

TEST(ContactLaws3d, ShippedLawsInAnyFrameGiveThe2dNumbersAndIgnoreTwist) {
  for (const auto& law : shipped_laws(0.0)) {
    SCOPED_TRACE(std::string(law->plugin().name()));
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    for (int trial = 0; trial < 5; ++trial) {
      Vec3 n{g(rng), g(rng), g(rng)};
      n = n / sdk::norm(n);
      Vec3 t = sdk::in_plane({g(rng), g(rng), g(rng)}, n);
      t = t / sdk::norm(t);
      const double twist = trial == 0 ? 0.0 : 30.0 * g(rng); // spin about n: not resisted
      expect_2d_numbers(*law, n, t, twist, false, 1e-12);
    }
  }
}

TEST(ContactLaws3d, TurningKeepsTheLengthAndRemovesTheNormalPart) {
  const auto law = linear_law(4.0e5, 3.0e5, 0.5, 0.4);
  ASSERT_EQ(law->history_width_3d(), 3u);
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 n{g(rng), g(rng), g(rng)};
    n = n / sdk::norm(n);
    const Vec3 v{g(rng), g(rng), g(rng)};
    std::array<double, 3> row{v.x, v.y, v.z};
    law->turn_history_3d(&n.x, row.data());
    const Vec3 turned = Vec3::load(row.data());
    EXPECT_NEAR(sdk::norm(turned) / sdk::norm(v), 1.0, 1e-14);
    EXPECT_NEAR(sdk::dot(turned, n), 0.0, 1e-14 * sdk::norm(v));
    // It points where the in-plane part of v points.
    const Vec3 plane = sdk::in_plane(v, n);
    EXPECT_NEAR(sdk::norm(sdk::cross(turned, plane)), 0.0, 1e-14 * sdk::norm(v) * sdk::norm(plane));
    EXPECT_GT(sdk::dot(turned, plane), 0.0);
    // A vector already in the plane stays where it is.
    const std::array<double, 3> before = row;
    law->turn_history_3d(&n.x, row.data());
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(row[static_cast<size_t>(k)], before[static_cast<size_t>(k)], 1e-15 * sdk::norm(v));
  }
  const Vec3 n{0.0, 0.6, 0.8};
  std::array<double, 3> zero{0.0, 0.0, 0.0};
  law->turn_history_3d(&n.x, zero.data());
  EXPECT_EQ(zero, (std::array<double, 3>{0.0, 0.0, 0.0}));
  std::array<double, 3> along{0.0, 3.0, 4.0}; // along n: no direction in the plane is left
  law->turn_history_3d(&n.x, along.data());
  EXPECT_NEAR(sdk::norm(Vec3::load(along.data())), 0.0, 1e-15);
}

TEST(ContactLaws3d, EvaluateTurnsTheHistoryBeforeTheLawSeesIt) {
  // A stuck contact (v_t = 0, no dashpot force) whose spring lies partly along the normal:
  // the law must see, and leave, the turned spring, so F_t = -k_t xi_turned, in the plane.
  const double k_t = 3.0e5;
  const auto law = linear_law(4.0e5, k_t, 0.5, 10.0);
  const State s{1e-4, 0.0, 0.0, 0.0, 0.01, 0.1};
  const Vec3 n{1.0, 0.0, 0.0};
  std::array<double, 3> xi{2e-6, 1e-6, 0.0}; // |xi| = sqrt(5) um, in the plane: 1 um along y
  const Outputs3d o = evaluate_3d(*law, s, n, {0.0, 1.0, 0.0}, 0.0, 1e-6, xi.data());
  const double length = std::sqrt(5.0) * 1e-6;
  EXPECT_NEAR(xi[0], 0.0, 1e-22);
  EXPECT_NEAR(xi[1], length, 1e-20);
  EXPECT_NEAR(o.force_tangential.x, 0.0, 1e-12);
  EXPECT_NEAR(o.force_tangential.y, -k_t * length, 1e-12);
}

TEST(ContactLaws3d, LawsWithout3dContactsAreRefusedWithTheFix) {
  const PluginHandle linear = linear_law_plugin();
  EXPECT_NO_THROW(require_contact_law_3d(*linear));

  // The same library as if built for ABI 1.1, whose manifest ends before contact_law_3d.
  millsim_plugin_manifest old = linear->manifest();
  old.abi_minor = 1;
  old.manifest_size = static_cast<uint32_t>(manifest_size_of_minor(1));
  ASSERT_EQ(manifest_problem(&old, linear->path()), "");
  const Plugin as_old(nullptr, &old, linear->path());
  EXPECT_EQ(as_old.contact_law_3d(), nullptr);
  EXPECT_FALSE(ContactModel(std::make_shared<const Plugin>(nullptr, &old, linear->path()),
                            {4.0e5, 3.0e5, 0.5, 0.4, 0.0, 0.0})
                   .has_3d());
  try {
    require_contact_law_3d(as_old);
    ADD_FAILURE() << "a 1.1 law was accepted for 3D";
  } catch (const PluginError& e) {
    const std::string what = e.what();
    for (const char* expected :
         {"contact law 'linear_spring_dashpot' (ABI 1.1", "has no 3D contacts",
          "rebuild it against ABI 1.2 and give it force_3d", "docs/writing-a-contact-law.md"})
      EXPECT_NE(what.find(expected), std::string::npos) << expected << "\n" << what;
  }

  // A 1.2 law without force_3d.
  millsim_plugin_manifest no_3d = linear->manifest();
  no_3d.contact_law_3d = nullptr;
  const Plugin without(nullptr, &no_3d, linear->path());
  try {
    require_contact_law_3d(without);
    ADD_FAILURE() << "a law without force_3d was accepted for 3D";
  } catch (const PluginError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("(ABI 1.3"), std::string::npos) << what;
    EXPECT_NE(what.find("defines no force_3d"), std::string::npos) << what;
  }
}

TEST(ContactLaws3d, ManifestWithABad3dHistoryKindIsRefused) {
  const PluginHandle linear = linear_law_plugin();
  millsim_plugin_manifest m = linear->manifest();
  const millsim_history_spec_3d bad[] = {{"shear_displacement", "m", -1, 7}};
  const millsim_contact_law_3d_api api{1, bad, linear->contact_law_3d()->evaluate};
  m.contact_law_3d = &api;
  const std::string problem = manifest_problem(&m, linear->path());
  EXPECT_NE(problem.find("'shear_displacement' has kind 7"), std::string::npos) << problem;
  const millsim_contact_law_3d_api no_evaluate{0, nullptr, nullptr};
  m.contact_law_3d = &no_evaluate;
  EXPECT_NE(manifest_problem(&m, linear->path()).find("no evaluate()"), std::string::npos);
}

TEST(ContactLaws3d, PluginsCommandSaysWhichLawsHave3dContacts) {
  const CliResult r = run_millsim(
      "plugins", std::string("MILLSIM_PLUGIN_PATH=") + MILLSIM_LAW_TEST_PLUGIN_DIR);
  EXPECT_EQ(r.code, 0) << r.output;
  const size_t linear = r.output.find("\nlinear_spring_dashpot (");
  ASSERT_NE(linear, std::string::npos) << r.output;
  const size_t next = r.output.find("\n\n", linear + 1);
  const std::string block = r.output.substr(linear, next - linear);
  EXPECT_NE(block.find("3D contacts: yes"), std::string::npos) << block;
  EXPECT_NE(block.find("history 3D: shear_displacement [m], tangent vector, odd under i <-> j"),
            std::string::npos)
      << block;
  const size_t test_law = r.output.find("\nwalton_braun_stiffnesses (");
  ASSERT_NE(test_law, std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3D contacts: no (2D scenes only)", test_law), std::string::npos)
      << r.output;
}

TEST(ContactLaws3d, PluginTestSaysTwoDOnlyForALawWithout3dContacts) {
  const CliResult r = run_millsim(std::string("plugin test ") + MILLSIM_LAW_TEST_PLUGIN_DIR +
                                  "/walton_braun_stiffnesses.so");
  EXPECT_NE(r.output.find("SKIP  3D contacts: 2D only: the law has no force_3d (ABI 1.3)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("PASS  3D:"), std::string::npos) << r.output;
}

TEST(ContactLaws3d, CalibrateContactRunsAnObliqueImpact) {
  const std::filesystem::path out = fresh_test_dir("calibrate_oblique_3d");
  const CliResult r = run_millsim("calibrate contact " + small_mill_scene +
                                  " --pair ball-liner --impact-angle 45 --impact-spin 20 -o " +
                                  out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("oblique 3D impact at 45 deg, spin 20 rad/s"), std::string::npos)
      << r.output;
  const std::string json = read_text(out / "contact.json");
  // A wall impact with friction: the normal restitution is the law's, the contact point's
  // tangential velocity is reduced, and the law books the energy lost.
  EXPECT_NEAR(json_number(json, "normal_restitution"), json_number(json, "restitution_target"),
              2e-3);
  EXPECT_LT(json_number(json, "tangential_restitution"), 1.0);
  const double lost = json_number(json, "kinetic_energy_lost_j");
  EXPECT_NEAR(json_number(json, "work_booked_j"), lost, 2e-3 * lost);
  std::filesystem::remove_all(out);
}

} // namespace
} // namespace millsim::test
