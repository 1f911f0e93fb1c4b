// Stiff and extreme cases, each with an asserted physical outcome: very stiff linear and
// steel Hertz contacts at the recommended step, restitution near 0 and 1, a mass ratio of
// 1000, 20 m/s impacts, a standing and a centrifuging mill, 5 % and 50 % filling, and time
// steps just under and just over the critical one.
#include "core/energy_watch.hpp"
#include "run/mill_run.hpp"
#include "output/power_figures.hpp"
#include "run/simulation.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"
#include "cli_support.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace millsim::test {
namespace {

namespace fs = std::filesystem;

constexpr double g = 9.81;

std::shared_ptr<const ContactModel> hertz_law(double youngs_modulus, double e) {
  const PluginHandle plugin = registry().load("hertz_mindlin", MILLSIM_KIND_CONTACT_LAW);
  return std::make_shared<ContactModel>(
      plugin, law_values(*plugin, {{"youngs_modulus", youngs_modulus}, {"restitution", e}}));
}

// The recommended step of a law for a pair: its contact time at speed v over
// TimeStepAdvice::steps_per_contact, as prepare_contacts() gives it for a scene.
double recommended_step(const ContactModel& law, double m_eff, double r_eff, double v,
                        double steps_per_contact = TimeStepAdvice::steps_per_contact) {
  // Disc inertia: the tangential mode's effective mass is m_eff / 3.
  return law.time_scales(m_eff, m_eff / 3.0, r_eff, v).contact_time / steps_per_contact;
}

// The ledger books dashpot work with half-step velocities: an error of first order in dt,
// about 2 % of the dissipated energy at e = 0.5 and 30 steps per contact. The energy
// balances below are held to this bound.
constexpr double ledger_accuracy = 0.05;

struct ImpactOutcome {
  double restitution;      // -(relative normal velocity after) / (before)
  double momentum_error;   // |p_after - p_before| / |p_before|
  double energy_error;     // |KE_before - KE_after - dissipated| / KE_before
  double max_overlap_ratio;
  std::string instability; // empty when the engine found none
};

// Two discs of diameters d1, d2 meet head-on at relative speed v, without gravity, with the
// recommended step of the law for this pair.
ImpactOutcome head_on(std::shared_ptr<const ContactModel> law, double d1, double d2, double v,
                      double steps_per_contact = TimeStepAdvice::steps_per_contact) {
  EngineSetup s;
  s.balls = make_balls({d1, d2});
  const double r1 = 0.5 * d1, r2 = 0.5 * d2;
  const double m1 = s.balls.mass[0], m2 = s.balls.mass[1];
  s.balls.x[0] = -r1 - 1e-4;
  s.balls.x[1] = r2 + 1e-4;
  s.balls.vx[0] = v * m2 / (m1 + m2); // centre of mass at rest
  s.balls.vx[1] = -v * m1 / (m1 + m2);
  const double m_eff = m1 * m2 / (m1 + m2);
  s.time_step = recommended_step(*law, m_eff, r1 * r2 / (r1 + r2), v, steps_per_contact);
  s.ball_ball = law;
  s.ball_liner = law;
  const double wall = 10.0 * (d1 + d2);
  s.liner = box_outline(-wall, -wall, wall, wall);
  s.gravity = {0.0, 0.0};
  Engine en(std::move(s));
  const double p0 = m1 * en.balls().vx[0] + m2 * en.balls().vx[1];
  const double ke0 = en.kinetic_energy();
  ImpactOutcome out{};
  // Until well after the contact: 1e-4 m of approach, then at most a few contact times.
  const double contact_time = law->time_scales(m_eff, m_eff / 3.0, r1 * r2 / (r1 + r2), v).contact_time;
  const double end = 2e-4 / v + 3.0 * contact_time;
  while (en.time() < end) {
    en.step();
    out.max_overlap_ratio = std::max(out.max_overlap_ratio, en.take_max_overlap_ratio());
    if (out.instability.empty() && out.max_overlap_ratio > 0.5)
      out.instability = "overlap beyond half a radius";
    if (const std::string why = en.instability(); !why.empty() && out.instability.empty())
      out.instability = why;
  }
  const Balls& b = en.balls();
  out.restitution = (b.vx[1] - b.vx[0]) / v; // approach was at -v
  const double p = m1 * b.vx[0] + m2 * b.vx[1];
  out.momentum_error = std::abs(p - p0) / (m1 * std::abs(b.vx[0]) + m2 * std::abs(b.vx[1]) + 1e-300);
  out.energy_error = std::abs(ke0 - en.kinetic_energy() - en.ledger().dissipated_total()) / ke0;
  return out;
}

// Ten discs dropped into a box under gravity, run for `duration`; the energy balance is
// watched as in a mill run. Returns the largest growth of the balance relative to the
// potential energy the drop released, and the kinetic energy left at the end relative to it.
struct SettleOutcome {
  double worst_growth; // [1] of the released energy
  double final_kinetic; // [1] of the released energy
  std::string violation;
};

SettleOutcome settle_in_box(std::shared_ptr<const ContactModel> law, double d, double dt,
                            double duration) {
  EngineSetup s;
  s.balls = make_balls(10, d);
  for (Eigen::Index i = 0; i < 10; ++i) {
    s.balls.x[i] = -0.05 + 0.011 * static_cast<double>(i % 5) * d / 0.01;
    s.balls.y[i] = -0.02 + 0.03 * static_cast<double>(i / 5) + 0.002 * static_cast<double>(i % 3);
  }
  s.liner = box_outline(-0.06 * d / 0.01, -0.05, 0.06 * d / 0.01, 0.1);
  s.ball_ball = law;
  s.ball_liner = law;
  s.time_step = dt;
  s.gravity = {0.0, -g};
  Engine en(std::move(s));
  const EnergyWatch watch(en);
  const double pe0 = en.potential_energy();
  SettleOutcome out{};
  double released = 0.0;
  while (en.time() < duration) {
    en.step();
    if (en.steps() % 100 == 0) {
      released = std::max(released, pe0 - en.potential_energy());
      out.worst_growth = std::max(out.worst_growth, watch.growth(en));
      if (out.violation.empty()) out.violation = watch.violation(en);
      if (out.violation.empty()) out.violation = en.instability();
    }
  }
  out.worst_growth /= released;
  out.final_kinetic = en.kinetic_energy() / released;
  return out;
}

TEST(ExtremeCases, LinearStiffness1e9AtTheRecommendedStep) {
  const auto law = linear_law(1e9, 7.5e8, 0.5, 0.5);
  const ImpactOutcome hit = head_on(law, 0.019, 0.019, 3.9);
  EXPECT_TRUE(hit.instability.empty()) << hit.instability;
  EXPECT_NEAR(hit.restitution, 0.5, 0.02);
  EXPECT_LT(hit.momentum_error, 1e-12);
  EXPECT_LT(hit.energy_error, ledger_accuracy);
  const double m = sphere_mass(0.01);
  const SettleOutcome bed =
      settle_in_box(law, 0.01, recommended_step(*law, 0.5 * m, 0.0025, 1.0), 0.3);
  EXPECT_TRUE(bed.violation.empty()) << bed.violation;
  EXPECT_LT(bed.worst_growth, ledger_accuracy);
  EXPECT_LT(bed.final_kinetic, 0.05) << "the dropped discs must come to rest";
}

TEST(ExtremeCases, SteelHertzModuliAtTheRecommendedStep) {
  const auto law = hertz_law(2e11, 0.5);
  const ImpactOutcome hit = head_on(law, 0.019, 0.019, 3.9);
  EXPECT_TRUE(hit.instability.empty()) << hit.instability;
  EXPECT_NEAR(hit.restitution, 0.5, 0.02);
  EXPECT_LT(hit.energy_error, ledger_accuracy);
  EXPECT_LT(hit.max_overlap_ratio, 0.01); // steel barely deforms
  const double m = sphere_mass(0.01);
  const SettleOutcome bed =
      settle_in_box(law, 0.01, recommended_step(*law, 0.5 * m, 0.0025, 1.0), 0.3);
  EXPECT_TRUE(bed.violation.empty()) << bed.violation;
  EXPECT_LT(bed.worst_growth, ledger_accuracy);
  EXPECT_LT(bed.final_kinetic, 0.05) << "the dropped discs must come to rest";
}

TEST(ExtremeCases, RestitutionNearZeroAndNearOne) {
  for (const double e : {0.01, 0.99}) {
    const auto law = linear_law(4e5, 3e5, e, 0.5);
    const ImpactOutcome hit = head_on(law, 0.025, 0.025, 2.0);
    EXPECT_TRUE(hit.instability.empty()) << e << ": " << hit.instability;
    EXPECT_NEAR(hit.restitution, e, 0.01) << e;
    EXPECT_GE(hit.restitution, 0.0) << "the balls must not pass through each other";
    EXPECT_LE(hit.restitution, 1.0) << "an impact must not gain energy";
    // The ledger's error is of first order in dt: four times the steps, a quarter of it
    // (at e = 0.01 it is 18 % of the impact energy at 30 steps per contact).
    const ImpactOutcome fine = head_on(law, 0.025, 0.025, 2.0, 120.0);
    EXPECT_LT(fine.energy_error, 0.35 * hit.energy_error + 1e-6) << e;
    EXPECT_NEAR(fine.restitution, e, 0.01) << e;
  }
}

TEST(ExtremeCases, MassRatio1000) {
  // Radius ratio 10: sphere masses differ by 1000.
  for (const auto& law : {linear_law(4e5, 3e5, 0.5, 0.5), hertz_law(2e11, 0.5)}) {
    const ImpactOutcome hit = head_on(law, 0.1, 0.01, 2.0);
    EXPECT_TRUE(hit.instability.empty()) << hit.instability;
    EXPECT_NEAR(hit.restitution, 0.5, 0.02);
    EXPECT_LT(hit.momentum_error, 1e-9);
    EXPECT_LT(hit.energy_error, ledger_accuracy);
  }
}

TEST(ExtremeCases, ImpactsAt20MetresPerSecond) {
  // Steel Hertz contacts: the exact damping realises e at any speed; steel barely deforms.
  const ImpactOutcome steel = head_on(hertz_law(2e11, 0.5), 0.019, 0.019, 20.0);
  EXPECT_TRUE(steel.instability.empty()) << steel.instability;
  EXPECT_NEAR(steel.restitution, 0.5, 0.02);
  EXPECT_LT(steel.max_overlap_ratio, 0.05);
  // The paper's soft linear spring: a deep but resolved contact. Its largest overlap is the
  // damped oscillator's, (v / w_d) exp(-zeta w t_m) sin(w_d t_m) at tan(w_d t_m) = w_d / (zeta w).
  const double e = 0.5, k = 4e5, m_eff = 0.5 * sphere_mass(0.019), v = 20.0;
  const double zeta = damping_ratio(e), w = std::sqrt(k / m_eff);
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  const double t_m = std::atan(wd / (zeta * w)) / wd;
  const double overlap = v / wd * std::exp(-zeta * w * t_m) * std::sin(wd * t_m);
  const ImpactOutcome soft = head_on(linear_law(k, 3e5, e, 0.5), 0.019, 0.019, v);
  EXPECT_TRUE(soft.instability.empty()) << soft.instability;
  EXPECT_NEAR(soft.restitution, e, 0.02);
  EXPECT_NEAR(soft.max_overlap_ratio, overlap / 0.0095, 0.02 * overlap / 0.0095);
  // Three times faster, the same spring would need more than half a radius: reported.
  const ImpactOutcome too_fast = head_on(linear_law(k, 3e5, e, 0.5), 0.019, 0.019, 60.0);
  EXPECT_NE(too_fast.instability.find("overlap"), std::string::npos) << too_fast.instability;
}

// The small test mill with overrides.
SceneSpec small_mill(const std::vector<std::string>& overrides) {
  return load_scene(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml", overrides);
}

// Slice power [W] of a run of the small mill.
PowerFigures small_mill_power(const std::vector<std::string>& overrides) {
  const SceneSpec s = small_mill(overrides);
  return simulate(s, build_mill(s)).power;
}

// The charge's angular momentum about the mill axis over that of the same balls turning
// rigidly with the shell (1: the charge turns with the shell). Mass-weighted, so a ball
// flying close to the axis cannot dominate it.
double co_rotation(const Engine& en, double mill_omega) {
  const Balls& b = en.balls();
  const double l = (b.mass * (b.x * b.vy - b.y * b.vx)).sum();
  const double l_rigid = (b.mass * (b.x.square() + b.y.square())).sum() * mill_omega;
  return l / l_rigid;
}

struct MillOutcome {
  PowerFigures power;
  double co_rotation; // mean over one more revolution after the run
};

// The co-rotation is averaged over a revolution, sampled every 50 steps: from one instant to
// the next it swings by about 0.1 at 60 % of critical speed and by a few hundredths at 150 %
// (seeds 1-8: 0.59-0.85 and 0.96-1.03 at the end of the run, their revolution means
// 0.66-0.70 and 0.96-0.99), so a single instant would depend on the exact trajectory.
MillOutcome run_small_mill(const std::vector<std::string>& overrides) {
  const SceneSpec s = small_mill(overrides);
  const MillModel model = build_mill(s);
  Engine en(model.setup);
  RunState state;
  run_mill(en, model.schedule, state, {});
  const double omega = model.schedule.mill_omega;
  const double end = en.time() + 2.0 * std::numbers::pi / omega;
  double sum = 0.0;
  int samples = 0;
  while (en.time() < end) {
    en.step();
    if (en.steps() % 50 == 0) {
      sum += co_rotation(en, omega);
      ++samples;
    }
  }
  return {power_figures(state.revolutions, WarmUp::fixed), sum / samples};
}

TEST(ExtremeCases, StandingMillDrawsNoPowerCentrifugingMillLess) {
  const MillOutcome at60 = run_small_mill({"run.revolutions=3", "run.settle_revolutions=1"});
  ASSERT_GT(at60.power.dissipation.mean, 0.0);

  // 0 % of critical speed: a scene cannot ask for it (a revolution never ends) ...
  EXPECT_THROW(small_mill({"mill.critical_speed_fraction=0.0"}), SceneError);
  // ... so the standing mill is run directly: after the charge has settled, the liner does
  // no work and the contacts dissipate next to nothing.
  const SceneSpec s = small_mill({});
  const MillModel model = build_mill(s);
  Engine en(model.setup);
  en.set_mill_speed(0.0);
  while (en.time() < 1.0)
    en.step();
  const EnergyLedger before = en.ledger();
  const double t0 = en.time();
  while (en.time() < t0 + 1.0)
    en.step();
  const EnergyLedger during = en.ledger() - before;
  EXPECT_EQ(during.liner_work, 0.0);
  EXPECT_LT(during.dissipated_total() / (en.time() - t0), 0.01 * at60.power.dissipation.mean);

  // 150 %: the charge is pressed to the shell and turns with it (at 60 % it cascades and
  // lags behind it); the power falls below the 60 % figure.
  //
  // Six settling revolutions: after three, a few balls still cascade inside the pressed
  // layer in some trajectories (2 of 16 tried stayed below 0.95, one at 0.90); after six,
  // all 16 (seeds 1-8, and the same with the damping coefficient changed in its last bit)
  // gave 0.958-0.994.
  const MillOutcome at150 = run_small_mill(
      {"mill.critical_speed_fraction=1.5", "run.revolutions=3", "run.settle_revolutions=6"});
  RecordProperty("co_rotation_60", sci(at60.co_rotation));
  RecordProperty("co_rotation_150", sci(at150.co_rotation));
  RecordProperty("power_ratio_150_60", sci(at150.power.dissipation.mean / at60.power.dissipation.mean));
  EXPECT_GT(at150.co_rotation, 0.93); // rigid rotation with the shell, within 7 %
  EXPECT_LT(at60.co_rotation, 0.9);  // the cascade runs against the shell
  EXPECT_GE(at150.power.dissipation.mean, 0.0);
  EXPECT_LT(at150.power.dissipation.mean, at60.power.dissipation.mean);
}

TEST(ExtremeCases, FillingFiveAndFiftyPercent) {
  const PowerFigures p5 = small_mill_power({"charge.filling=0.05", "run.revolutions=3"});
  const PowerFigures p50 = small_mill_power({"charge.filling=0.5", "run.revolutions=3"});
  EXPECT_GT(p5.dissipation.mean, 0.0);
  EXPECT_GT(p50.dissipation.mean, p5.dissipation.mean);
  // Both estimates agree where the charge is large enough for a steady state.
  EXPECT_LT(p50.estimate_gap(), 0.1);
}

TEST(ExtremeCases, TimeStepJustUnderTheCriticalStepAndJustOver) {
  // An isolated pair, for which the critical step is derived, is stable just under it: no
  // energy is gained and the rebound is a rebound.
  const auto law = linear_law(4e5, 3e5, 0.5, 0.5);
  const double m_eff = 0.5 * sphere_mass(0.019);
  const TimeScales t = law->time_scales(m_eff, m_eff / 3.0, 0.00475, 3.9);
  const ImpactOutcome hit = head_on(law, 0.019, 0.019, 3.9, t.contact_time / (0.9 * t.critical_time_step));
  EXPECT_TRUE(hit.instability.empty()) << hit.instability;
  EXPECT_GE(hit.restitution, 0.0);
  EXPECT_LE(hit.restitution, 1.0);

  // A mill scene just over the critical step is refused, naming both steps.
  const double critical = prepare_contacts(small_mill({})).time_steps.critical;
  try {
    build_mill(small_mill({"run.time_step=" + std::to_string(1.1 * critical)}));
    FAIL() << "a step above the critical one was accepted";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("critical step"), std::string::npos) << what;
    EXPECT_NE(what.find("use at most"), std::string::npos) << what;
  }
  // Forced past the refusal (the engine used directly), the run is stopped.
  const SceneSpec s = small_mill({"run.revolutions=2"});
  MillModel forced = build_mill(s);
  forced.setup.time_step = 1.1 * critical;
  Engine over(forced.setup);
  RunState state;
  EXPECT_THROW(run_mill(over, forced.schedule, state, {}), InstabilityError);

  // Just under it, a packed bed (a ball held by several neighbours is stiffer than one
  // pair) stays finite but gains energy from the integrator, many times M g D over a
  // revolution: the energy watch stops it, so no such power is ever reported.
  MillModel under = forced;
  under.setup.time_step = 0.9 * critical;
  Engine near(under.setup);
  RunState near_state;
  try {
    run_mill(near, under.schedule, near_state, {});
    FAIL() << "a mill at 0.9 of the critical step ran to the end";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("energy balance"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fastest ball"), std::string::npos) << e.what();
  }
}

TEST(ExtremeCases, AnEnergyBlowUpExitsWithThreeAndWritesNoResult) {
  const fs::path dir = fresh_test_dir("energy_blow_up");
  const double critical = prepare_contacts(small_mill({})).time_steps.critical;
  char step[64];
  std::snprintf(step, sizeof step, "%.17g", 0.9 * critical);
  const CliResult r = run_millsim("run " + small_mill_scene + " --set run.time_step=" + step +
                                  " -o " + dir.string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("warning: run.time_step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("energy balance"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("likely cause"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  // power.csv holds only revolutions that ended before the blow-up, all finite.
  const std::string csv = read_text(dir / "power.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("inf"), std::string::npos) << csv;
  fs::remove_all(dir);
}

} // namespace
} // namespace millsim::test
