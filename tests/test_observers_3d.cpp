// Observers on the 3D engine (observe/ fed by StepContacts3d): hand-built contacts land in
// the bins they must; the same contacts through the 2D and the 3D hook give the same spectra
// and wear map; on a whole mill the spectra and the wear maps (liner and end walls) account
// for exactly the energy the ledger books, and observing changes nothing; the charge
// profile's solid fraction of a simple cubic lattice is pi / 6.
#include "cli_support.hpp"
#include "core3d/engine_3d.hpp"
#include "observe/charge_profile.hpp"
#include "observe/end_wall_wear.hpp"
#include "observe/impact_spectra.hpp"
#include "observe/wear_map.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

namespace millsim {
namespace {

constexpr double pi = std::numbers::pi;

// A square outline of half-width 0.1 m, counter-clockwise, shell only: one period of four
// 0.2 m segments, primitive 0 along x = 0.1 from y = -0.1 up.
std::vector<millsim_primitive> square_outline() {
  const double c[5][2] = {{0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}, {0.1, -0.1}};
  std::vector<millsim_primitive> out;
  for (int k = 0; k < 4; ++k)
    out.push_back({MILLSIM_SEGMENT, MILLSIM_SURFACE_SHELL, c[k][0], c[k][1], c[k + 1][0],
                   c[k + 1][1], 0.0, 0.0});
  out[2].surface = MILLSIM_SURFACE_LIFTER; // one face counted as a lifter's
  return out;
}

// One step's contacts, written once for both engines: a pair (0, 1) alive in steps 1-3, a
// ball-liner contact of ball 2 on primitive 0 in steps 2-3, one on primitive 2 (a lifter's
// face) in step 3, a corner contact (vertex 1) in step 2, and for the 3D hook an end wall
// contact of ball 2 with wall 1 in steps 2-4.
struct HandBuilt {
  static constexpr double angle = 0.7; // mill angle [rad]
  std::vector<BallPair> pairs;
  std::vector<WallContact> walls_2d;
  std::vector<WallContact3d> walls_3d;
  std::vector<EndWallContact3d> ends;
  ContactBatchBuffer pair_2d, wall_2d;
  ContactBatch3dBuffer pair_3d, wall_3d, end_3d;

  // (x, y) of a point given in the mill frame, in the lab frame.
  static std::array<double, 2> lab(double mx, double my) {
    return {std::cos(angle) * mx - std::sin(angle) * my,
            std::sin(angle) * mx + std::cos(angle) * my};
  }

  template <class Batch>
  static void set(Batch& b, size_t c, double rate, double normal, double tangential, double slip) {
    b.overlap_rate[c] = rate;
    b.work_normal_damping[c] = normal;
    b.work_tangential_damping[c] = tangential;
    b.work_friction_slip[c] = slip;
  }

  void fill(int step) {
    pairs.clear(), walls_2d.clear(), walls_3d.clear(), ends.clear();
    if (step <= 3) pairs.push_back({0, 1});
    auto wall = [&](int feature, int surface, std::array<double, 2> p) {
      walls_2d.push_back({2, feature, surface, p[0], p[1], 0.0, 0.0});
      walls_3d.push_back({2, feature, surface, p[0], p[1]});
    };
    if (step == 2 || step == 3) wall(0, MILLSIM_SURFACE_SHELL, lab(0.1, 0.03)); // s = 0.13
    if (step == 3) wall(2, MILLSIM_SURFACE_LIFTER, lab(-0.1, -0.02));           // s = 0.12 on 2
    if (step == 2) wall(4 + 1, MILLSIM_SURFACE_SHELL, lab(0.1, 0.1));
    if (step >= 2 && step <= 4) ends.push_back({2, 1, 0.03, 0.04}); // radius 0.05
    pair_2d.resize(pairs.size()), pair_3d.resize(pairs.size());
    wall_2d.resize(walls_2d.size()), wall_3d.resize(walls_3d.size());
    end_3d.resize(ends.size());
    for (size_t c = 0; c < pairs.size(); ++c) {
      set(pair_2d, c, 0.5 / step, 1e-3, 2e-4, 3e-5);
      set(pair_3d, c, 0.5 / step, 1e-3, 2e-4, 3e-5);
    }
    for (size_t c = 0; c < walls_2d.size(); ++c) {
      const double normal = c == 0 ? 4e-3 : 8e-3;
      set(wall_2d, c, 0.2, normal, 1e-3, 5e-4);
      set(wall_3d, c, 0.2, normal, 1e-3, 5e-4);
    }
    for (size_t c = 0; c < ends.size(); ++c)
      set(end_3d, c, 0.3, 2e-3, 1e-4, 1e-4);
  }
};

constexpr double dt = 1e-4;

template <class Observer> void feed_3d(Observer& o, HandBuilt& h, int steps) {
  Balls3d balls(3);
  for (int k = 1; k <= steps; ++k) {
    h.fill(k);
    o.observe(StepContacts3d{static_cast<uint64_t>(k),
                             k * dt,
                             dt,
                             HandBuilt::angle,
                             0.0,
                             0.05,
                             0.0,
                             balls,
                             {},
                             h.pairs,
                             h.pair_3d,
                             h.walls_3d,
                             h.wall_3d,
                             h.ends,
                             h.end_3d});
  }
}

template <class Observer> void feed_2d(Observer& o, HandBuilt& h, int steps) {
  Balls balls(3);
  for (int k = 1; k <= steps; ++k) {
    h.fill(k);
    o.observe(StepContacts{static_cast<uint64_t>(k), k * dt, dt, HandBuilt::angle, 0.0, balls,
                           h.pairs, h.pair_2d, h.walls_2d, h.wall_2d});
  }
}

double total(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v)
    s += x;
  return s;
}

// The bin of `spectrum` holding `events` events: exactly one, checked to hold `value`.
void expect_one_event(const observe::Spectrum& spectrum, const observe::LogBins& bins, double value,
                      double energy, const char* what) {
  EXPECT_DOUBLE_EQ(total(spectrum.events), 1.0) << what;
  for (size_t b = 0; b < bins.size(); ++b) {
    if (spectrum.events[b] == 0.0) continue;
    EXPECT_LE(bins.lower(b), value) << what;
    EXPECT_LT(value, bins.upper(b)) << what;
    EXPECT_NEAR(spectrum.energy[b], energy, 1e-15) << what;
  }
}

// Window: steps 2 to 5 (start_step 1).
TEST(Observers3d, HandBuiltContactsLandInTheirBins) {
  HandBuilt h;
  observe::ImpactSpectra spectra(1, 5, pair_class_count_3d);
  feed_3d(spectra, h, 5);
  const observe::SpectraResult r = spectra.result();
  EXPECT_NEAR(r.window_s, 4 * dt, 1e-15);
  // The pair: born in step 1 at 0.5 m/s, two steps (2, 3) in the window.
  expect_one_event(r.by_energy[ball_ball], r.energy_bins, 2 * 1.23e-3, 2 * 1.23e-3, "pair");
  expect_one_event(r.by_velocity[ball_ball], r.velocity_bins, 0.5, 2 * 1.23e-3, "pair");
  // Ball 2 on primitive 0 (steps 2, 3) and on the corner (step 2) are two shell collisions.
  EXPECT_DOUBLE_EQ(total(r.by_energy[ball_shell].events), 2.0);
  EXPECT_NEAR(total(r.by_energy[ball_shell].energy), 2 * (4e-3 + 1.5e-3) + (8e-3 + 1.5e-3), 1e-15);
  expect_one_event(r.by_energy[ball_lifter], r.energy_bins, 8e-3 + 1.5e-3, 8e-3 + 1.5e-3,
                   "lifter face");
  expect_one_event(r.by_energy[ball_end_wall], r.energy_bins, 3 * 2.2e-3, 3 * 2.2e-3, "end wall");
  expect_one_event(r.by_velocity[ball_end_wall], r.velocity_bins, 0.3, 3 * 2.2e-3, "end wall");

  observe::WearMap wear(square_outline(), 1, 0.05);
  feed_3d(wear, h, 5);
  const observe::WearResult w = wear.result();
  ASSERT_EQ(w.periods, 1);
  ASSERT_EQ(w.bins.size(), 4u * 5u); // four bins and a corner per primitive
  // Primitive 0, s = 0.13: its third bin [0.10, 0.15).
  EXPECT_EQ(w.bins[2].primitive, 0);
  EXPECT_NEAR(w.bins[2].s0, 0.10, 1e-12);
  EXPECT_NEAR(w.bins[2].s1, 0.15, 1e-12);
  EXPECT_NEAR(w.bins[2].normal, 2 * 4e-3, 1e-15);
  EXPECT_NEAR(w.bins[2].shear, 2 * 1.5e-3, 1e-15);
  // The corner where primitive 0 ends (vertex 1) right after primitive 0's bins.
  EXPECT_EQ(w.bins[4].vertex, 1);
  EXPECT_NEAR(w.bins[4].normal, 8e-3, 1e-15);
  // Primitive 2 at 0.12 along it: bin [0.10, 0.15) of primitive 2, a lifter bin.
  EXPECT_EQ(w.bins[12].primitive, 2);
  EXPECT_EQ(w.bins[12].surface, MILLSIM_SURFACE_LIFTER);
  EXPECT_NEAR(w.bins[12].normal, 8e-3, 1e-15);
  double elsewhere = 0.0;
  for (size_t b = 0; b < w.bins.size(); ++b)
    if (b != 2 && b != 4 && b != 12) elsewhere += w.bins[b].normal + w.bins[b].shear;
  EXPECT_EQ(elsewhere, 0.0);

  // End walls: rings of 0.02 m out to 0.1 m; radius 0.05 is wall 1's third ring.
  observe::EndWallWear ends(0.1, 1, 0.02);
  feed_3d(ends, h, 5);
  const observe::EndWallWearResult e = ends.result();
  ASSERT_EQ(e.bins.size(), 10u);
  EXPECT_EQ(e.bins[7].wall, 1);
  EXPECT_NEAR(e.bins[7].r0, 0.04, 1e-12);
  EXPECT_NEAR(e.bins[7].r1, 0.06, 1e-12);
  EXPECT_NEAR(e.bins[7].area(), pi * (0.06 * 0.06 - 0.04 * 0.04), 1e-15);
  EXPECT_NEAR(e.bins[7].normal, 3 * 2e-3, 1e-15);
  EXPECT_NEAR(e.bins[7].shear, 3 * 2e-4, 1e-15);
  double other_rings = 0.0;
  for (size_t b = 0; b < e.bins.size(); ++b)
    if (b != 7) other_rings += e.bins[b].normal + e.bins[b].shear;
  EXPECT_EQ(other_rings, 0.0);
}

// End wall contacts by angle in the mill frame, which turns with the shell: eight sectors of
// 45 degrees (bin length 2 pi 0.1 / 8 at the 0.1 m shell). At mill angle 40.1 degrees
// (0.7 rad) a contact on wall 0 at lab angle 100 degrees is at 59.9 in the mill frame
// (sector 1), one on wall 1 at lab angle 20 degrees at -20.1, i.e. 339.9 (sector 7); half a
// turn later the lab point at 100 degrees is at 239.9 (sector 5) of wall 0.
TEST(Observers3d, EndWallContactsLandInTheirSectorOfTheTurningFrame) {
  observe::EndWallWear ends(0.1, 0, 2.0 * pi * 0.1 / 8.0);
  Balls3d balls(2);
  ContactBatch3dBuffer none, batch;
  const auto at = [](double degrees) {
    const double a = degrees * pi / 180.0;
    return std::array<double, 2>{0.05 * std::cos(a), 0.05 * std::sin(a)};
  };
  const double angles[2] = {0.7, 0.7 + pi};
  for (int k = 0; k < 2; ++k) {
    std::vector<EndWallContact3d> contacts{{0, 0, at(100)[0], at(100)[1]}};
    if (k == 0) contacts.push_back({1, 1, at(20)[0], at(20)[1]});
    batch.resize(contacts.size());
    for (size_t c = 0; c < contacts.size(); ++c) {
      batch.work_normal_damping[c] = (k == 0 ? 1e-3 : 4e-3) * static_cast<double>(c + 1);
      batch.work_tangential_damping[c] = 1e-4;
      batch.work_friction_slip[c] = 2e-4;
    }
    ends.observe(StepContacts3d{static_cast<uint64_t>(k + 1),
                                (k + 1) * dt,
                                dt,
                                angles[k],
                                0.0,
                                0.1,
                                0.07,
                                balls,
                                {},
                                {},
                                none,
                                {},
                                none,
                                contacts,
                                batch});
  }
  const observe::EndWallWearResult r = ends.result();
  EXPECT_EQ(r.radius, 0.1);
  ASSERT_EQ(r.sectors.size(), 16u);
  for (size_t b = 0; b < 16; ++b) {
    EXPECT_EQ(r.sectors[b].wall, b < 8 ? 0 : 1);
    EXPECT_NEAR(r.sectors[b].theta0, static_cast<double>(b % 8) * pi / 4.0, 1e-12);
    EXPECT_NEAR(r.sectors[b].theta1, static_cast<double>(b % 8 + 1) * pi / 4.0, 1e-12);
    EXPECT_NEAR(r.sectors[b].area(0.1), pi * 0.01 / 8.0, 1e-15);
  }
  const double want_normal[16] = {0, 1e-3, 0, 0, 0, 4e-3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2e-3};
  const double want_shear[16] = {0, 3e-4, 0, 0, 0, 3e-4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3e-4};
  for (size_t b = 0; b < 16; ++b) {
    EXPECT_NEAR(r.sectors[b].normal, want_normal[b], 1e-15) << b;
    EXPECT_NEAR(r.sectors[b].shear, want_shear[b], 1e-15) << b;
  }
  // The rings (one of 0.1 m: round(0.1 / 0.0785)) hold the same energy, wall by wall.
  ASSERT_EQ(r.bins.size(), 2u);
  EXPECT_NEAR(r.bins[0].normal, 5e-3, 1e-15);
  EXPECT_NEAR(r.bins[1].normal, 2e-3, 1e-15);
  EXPECT_NEAR(r.bins[0].shear, 6e-4, 1e-15);
}

// The 3D hook with every contact at one axial position is the 2D hook: same bins, bit for bit.
TEST(Observers3d, SameContactsGiveThe2dObserversResults) {
  HandBuilt h;
  observe::ImpactSpectra s2(1, 5), s3(1, 5);
  feed_2d(s2, h, 5);
  feed_3d(s3, h, 5);
  const observe::SpectraResult a = s2.result(), b = s3.result();
  EXPECT_EQ(a.window_s, b.window_s);
  EXPECT_EQ(a.classes, pair_class_count);
  for (int c = 0; c < pair_class_count; ++c) {
    EXPECT_EQ(a.by_energy[c].events, b.by_energy[c].events) << c;
    EXPECT_EQ(a.by_energy[c].energy, b.by_energy[c].energy) << c;
    EXPECT_EQ(a.by_velocity[c].events, b.by_velocity[c].events) << c;
    EXPECT_EQ(a.by_velocity[c].energy, b.by_velocity[c].energy) << c;
  }
  observe::WearMap w2(square_outline(), 1, 0.05), w3(square_outline(), 1, 0.05);
  feed_2d(w2, h, 5);
  feed_3d(w3, h, 5);
  const observe::WearResult x = w2.result(), y = w3.result();
  ASSERT_EQ(x.bins.size(), y.bins.size());
  for (size_t k = 0; k < x.bins.size(); ++k) {
    EXPECT_EQ(x.bins[k].normal, y.bins[k].normal) << k;
    EXPECT_EQ(x.bins[k].shear, y.bins[k].shear) << k;
  }
}

// A simple cubic lattice of spheres (radius r, spacing 2 r) fills pi / 6 of its volume; the
// profile, projected along the axis, must show that over whole lattice cells, whether the
// axial length is a slab's period or a whole mill's length (its period is then longer).
TEST(Observers3d, ChargeProfileOfACubicLatticeIsPiOverSix) {
  const double r = 0.005, a = 2 * r;
  const int side = 10, layers = 3;
  Balls3d balls(side * side * layers);
  Eigen::Index k = 0;
  for (int iz = 0; iz < layers; ++iz)
    for (int iy = 0; iy < side; ++iy)
      for (int ix = 0; ix < side; ++ix, ++k) {
        balls.x[k] = -0.05 + (ix + 0.5) * a;
        balls.y[k] = -0.05 + (iy + 0.5) * a;
        balls.z[k] = (iz + 0.5) * a;
        balls.radius[k] = r;
      }
  const double axial = layers * a;
  const ContactBatch3dBuffer none;
  for (const auto& [period, length] : {std::pair{axial, 0.0}, std::pair{axial + 0.04, axial}}) {
    observe::ChargeProfile profile(0.1, a / 20, 1.0, 0);
    profile.observe(StepContacts3d{
        1, dt, dt, 0.0, 0.0, period, length, balls, {}, {}, none, {}, none, {}, none});
    ASSERT_EQ(profile.samples(), 1);
    const observe::OccupancyGrid g = profile.occupancy();
    double inside = 0.0, outside = 0.0, sum = 0.0;
    long cells = 0;
    for (int j = 0; j < g.n; ++j)
      for (int i = 0; i < g.n; ++i) {
        const double v = g.value[static_cast<size_t>(j * g.n + i)];
        sum += v;
        if (std::abs(g.centre(i)) < 0.05 && std::abs(g.centre(j)) < 0.05) {
          inside += v;
          ++cells;
        } else {
          outside += v;
        }
      }
    EXPECT_EQ(outside, 0.0);
    // The midpoint rule on cells of r / 10 [m]: within 0.5 % of the sphere volume.
    EXPECT_NEAR(inside / static_cast<double>(cells), pi / 6, 0.005 * pi / 6) << length;
    const double volume = sum * g.cell * g.cell * axial;
    const double spheres = static_cast<double>(balls.size());
    EXPECT_NEAR(volume, spheres * 4.0 / 3.0 * pi * r * r * r, 0.005 * volume) << length;
  }
}

struct All3d : ContactObserver3d {
  std::vector<ContactObserver3d*> to;
  void observe(const StepContacts3d& step) override {
    for (auto* o : to)
      o->observe(step);
  }
};

// A whole mill turning, its loosely placed balls thrown at 3 m/s outwards and at 2 m/s
// towards the nearer end wall so that every class of contact occurs within a few thousand
// steps: every joule the ledger books in the window, by class and mode, is in the spectra
// and in the wear maps (liner and end walls), and the run steps bit for bit as one without
// observers.
TEST(Observers3d, WholeMillSpectraAndWearMapsSumToTheLedger) {
  const SceneSpec s =
      load_scene(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill_3d.toml", {"charge.filling=0.1"});
  MillModel model = build_mill(s);
  Balls3d& thrown = model.setup_3d->balls;
  for (Eigen::Index i = 0; i < thrown.size(); ++i) {
    const double r = std::hypot(thrown.x[i], thrown.y[i]) + 1e-12;
    thrown.vx[i] = 3.0 * thrown.x[i] / r;
    thrown.vy[i] = 3.0 * thrown.y[i] / r;
    thrown.vz[i] = thrown.z[i] < 0.5 * s.mill_length ? -2.0 : 2.0;
  }
  Engine3d observed(*model.setup_3d), plain(*model.setup_3d);
  const uint64_t start = 1000, steps = 5000;
  observe::ImpactSpectra spectra(start, 5, pair_class_count_3d);
  observe::WearMap wear(model.setup_3d->liner, start, 0.004);
  observe::EndWallWear ends(0.127, start, 0.01);
  All3d all;
  all.to = {&spectra, &wear, &ends};
  observed.set_observer(&all);
  EnergyLedger before;
  for (Engine3d* e : {&observed, &plain}) {
    e->set_mill_speed(model.schedule.mill_omega);
    for (uint64_t k = 0; k < steps; ++k) {
      e->step();
      if (e == &observed && e->steps() == start) before = e->ledger();
    }
  }
  ASSERT_EQ(observed.balls().size(), plain.balls().size());
  EXPECT_TRUE((observed.balls().x == plain.balls().x).all());
  EXPECT_TRUE((observed.balls().vz == plain.balls().vz).all());
  EXPECT_TRUE((observed.balls().wy == plain.balls().wy).all());

  const EnergyLedger& after = observed.ledger();
  auto in_window = [&](int c, int m) { return after.dissipated[c][m] - before.dissipated[c][m]; };
  const observe::SpectraResult r = spectra.result();
  EXPECT_NEAR(r.window_s, (steps - start) * s.time_step, 1e-3 * s.time_step);
  for (int c = 0; c < pair_class_count_3d; ++c) {
    double want = 0.0;
    for (int m = 0; m < dissipation_mode_count; ++m)
      want += in_window(c, m);
    if (c != ball_lifter) {
      EXPECT_GT(want, 0.0) << pair_class_names[c];
    }
    for (const auto* spectrum : {&r.by_energy[c], &r.by_velocity[c]})
      EXPECT_NEAR(total(spectrum->energy), want, 1e-9 * want + 1e-300) << pair_class_names[c];
  }
  double normal = 0.0, shear = 0.0;
  for (const observe::WearBin& b : wear.result().bins)
    normal += b.normal, shear += b.shear;
  const double liner_normal =
      in_window(ball_shell, normal_damping) + in_window(ball_lifter, normal_damping);
  const double liner_shear =
      in_window(ball_shell, tangential_damping) + in_window(ball_shell, friction_slip) +
      in_window(ball_lifter, tangential_damping) + in_window(ball_lifter, friction_slip);
  EXPECT_NEAR(normal, liner_normal, 1e-9 * liner_normal);
  EXPECT_NEAR(shear, liner_shear, 1e-9 * liner_shear + 1e-300);
  // The end walls' rings and their sectors by angle: two partitions of the same energy.
  const observe::EndWallWearResult e = ends.result();
  double ring_normal = 0.0, ring_shear = 0.0, sector_normal = 0.0, sector_shear = 0.0;
  for (const observe::EndWallBin& b : e.bins)
    ring_normal += b.normal, ring_shear += b.shear;
  for (const observe::EndWallSector& b : e.sectors)
    sector_normal += b.normal, sector_shear += b.shear;
  EXPECT_EQ(e.sectors.size(), 2u * 80u); // 2 pi 0.127 / 0.01, rounded, per wall
  const double end_normal = in_window(ball_end_wall, normal_damping);
  const double end_shear =
      in_window(ball_end_wall, tangential_damping) + in_window(ball_end_wall, friction_slip);
  EXPECT_GT(end_normal, 0.0);
  for (const double got : {ring_normal, sector_normal})
    EXPECT_NEAR(got, end_normal, 1e-9 * end_normal);
  for (const double got : {ring_shear, sector_shear})
    EXPECT_NEAR(got, end_shear, 1e-9 * end_shear + 1e-300);
}

// `millsim run` of both 3D models with every observer on (a 0.15 m mill, a shorter settle:
// a few seconds): the files are written, their headers state the scaling, and the spectra's
// unscaled total is the run's measured dissipation (same window).
TEST(Observers3dRun, BothModelsWriteTheObserversFilesScaledAsThePower) {
  namespace fs = std::filesystem;
  const std::string on = " --set output.impact_spectra=true --set output.wear_map=true"
                         " --set output.charge_profile=true --set mill.diameter=0.15"
                         " --set charge.filling=0.2 --set run.settle_time=0.15";
  for (const char* kind : {"slab", "mill_3d"}) {
    const bool mill = std::string(kind) == "mill_3d";
    const fs::path dir = test::fresh_test_dir(std::string("observers_3d_").append(kind));
    const std::string scene =
        MILLSIM_SOURCE_DIR "/tests/scenes/small_" + std::string(kind) + ".toml";
    const test::CliResult r = test::run_millsim("run " + scene + " -o " + dir.string() + on);
    ASSERT_EQ(r.code, 0) << r.output;
    for (const char* f :
         {"impact_spectra.csv", "impact_energy_density.png", "wear_map.csv", "wear_map.png",
          "wear_profile.png", "charge_occupancy.csv", "charge_profile.png"})
      EXPECT_TRUE(fs::exists(dir / f)) << kind << " " << f;
    EXPECT_EQ(fs::exists(dir / "end_wall_wear.csv"), mill) << kind;
    EXPECT_EQ(fs::exists(dir / "end_wall_wear.png"), mill) << kind;
    EXPECT_EQ(fs::exists(dir / "end_wall_wear_by_angle.csv"), mill) << kind;
    EXPECT_EQ(fs::exists(dir / "end_wall_wear_by_angle.png"), mill) << kind;
    if (mill) { // by angle and by radius: the same power, wall by wall
      const auto power = [&](const char* file, int wall) {
        double sum = 0.0;
        for (const auto& row : test::csv_rows(test::read_text(dir / file)))
          if (row.size() == 6 && row[0] == std::to_string(wall))
            sum += std::stod(row[3]) + std::stod(row[4]);
        return sum;
      };
      for (int wall = 0; wall < 2; ++wall) {
        const double radial = power("end_wall_wear.csv", wall);
        EXPECT_GT(radial, 0.0) << wall;
        EXPECT_NEAR(power("end_wall_wear_by_angle.csv", wall), radial, 1e-6 * radial) << wall;
      }
    }
    const std::string spectra = test::read_text(dir / "impact_spectra.csv");
    EXPECT_NE(spectra.find(mill ? "full mill (not scaled: the whole mill)" : "full mill (slab x "),
              std::string::npos)
        << spectra.substr(0, 200);
    EXPECT_EQ(spectra.find("ball_end_wall,") != std::string::npos, mill) << kind;
    EXPECT_NE(test::read_text(dir / "charge_occupancy.csv").find("solid volume fraction"),
              std::string::npos);
    const std::string summary = test::read_text(dir / "summary.json");
    const std::string observed = summary.substr(summary.find("\"impact_spectra\""));
    const double own = test::json_number(observed, mill ? "mill_power_w" : "slab_power_w");
    const double measured = test::json_number(summary, "slice_power_w");
    EXPECT_NEAR(own, measured, 1e-3 * measured) << kind;
    EXPECT_GT(test::json_number(summary, "morrell_toe_deg"), 180.0) << kind;
    if (mill) {
      EXPECT_GT(test::json_number(summary, "end_wall_normal_power_w"), 0.0);
      EXPECT_NEAR(
          test::json_number(observed.substr(observed.find("\"ball_end_wall\"")), "power_w"),
          test::json_number(summary.substr(summary.find("slice_power_by_pair_w")), "ball_end_wall"),
          1e-3 * measured);
    }
    fs::remove_all(dir);
  }
}

} // namespace
} // namespace millsim
