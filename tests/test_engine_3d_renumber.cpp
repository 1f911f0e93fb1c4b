// The 3D engine's renumbering of the balls in cell order (Engine3dSetup::sort_every_rebuilds):
// an engine that renumbers at every rebuild of its neighbour list follows one that never
// does, ball by ball (matched by ball_ids()) and contact by contact, histories and impact
// spectra included, from the same state with contacts in flight; and a checkpoint taken
// between renumberings restores the balls' numbers. Only the sums' order differs, so over a
// few hundred steps the two agree to rounding.
#include "core3d/engine_3d.hpp"
#include "observe/impact_spectra.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>
#include <vector>

namespace millsim::test {
namespace {

const std::string small_mill_3d = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill_3d.toml";

// A contact named by the set-up's ball numbers: (lower ball, other ball or feature, liner?).
using ContactKey = std::tuple<uint32_t, int64_t, bool>;

// The history of a pair seen from its other ball is the law's (its declared parities).
std::map<ContactKey, ContactState3d> contacts_by_id(const Engine3d& e, const ContactModel& law) {
  const std::vector<uint32_t>& id = e.ball_ids();
  std::map<ContactKey, ContactState3d> out;
  for (ContactState3d c : e.contacts()) {
    ContactKey key{id[c.ball], c.other, c.liner};
    if (!c.liner) {
      const uint32_t j = id[static_cast<uint32_t>(c.other)];
      key = {std::min(j, id[c.ball]), std::max(j, id[c.ball]), false};
      if (j < id[c.ball]) { // the same pair seen from its other ball: the normal turns round
        for (int a = 0; a < 3; ++a)
          c.normal[a] = -c.normal[a], c.force_tangential[a] = -c.force_tangential[a];
        law.swap_history_3d(c.history.data());
      }
    }
    out.emplace(key, c);
  }
  return out;
}

// The mill of small_mill_3d.toml turning with its charge fallen in (contacts with liner, end
// walls and each other in flight), saved; `sort_every` as asked.
struct TurningMill {
  MillModel model = build_mill(load_scene(small_mill_3d, {}));
  BinaryWriter saved;
  TurningMill() {
    Engine3dSetup setup = *model.setup_3d;
    setup.sort_every_rebuilds = 0;
    Engine3d e(setup);
    e.set_mill_speed(model.schedule.mill_omega);
    for (int k = 0; k < 15000; ++k)
      e.step();
    e.save(saved);
  }
  Engine3d engine(int sort_every) const {
    Engine3dSetup setup = *model.setup_3d;
    setup.sort_every_rebuilds = sort_every;
    Engine3d e(setup);
    BinaryReader in(saved.bytes());
    e.restore(in);
    return e;
  }
};

bool is_identity(const std::vector<uint32_t>& ids) {
  for (size_t k = 0; k < ids.size(); ++k)
    if (ids[k] != k) return false;
  return true;
}

TEST(Engine3dRenumber, ARenumberingEngineFollowsAPlainOneBallByBallAndContactByContact) {
  const TurningMill mill;
  Engine3d plain = mill.engine(0);
  Engine3d sorted = mill.engine(1);
  EXPECT_TRUE(is_identity(sorted.ball_ids())); // saved by a plain engine
  observe::ImpactSpectra plain_spectra(plain.steps(), 5, pair_class_count_3d);
  observe::ImpactSpectra sorted_spectra(sorted.steps(), 5, pair_class_count_3d);
  plain.set_observer(&plain_spectra);
  sorted.set_observer(&sorted_spectra);
  const uint64_t rebuilds_before = sorted.neighbour_rebuilds();
  for (int k = 0; k < 400; ++k) {
    plain.step();
    sorted.step();
  }
  ASSERT_GE(sorted.neighbour_rebuilds(), rebuilds_before + 2) << "no renumbering to test";
  const std::vector<uint32_t>& ids = sorted.ball_ids();
  ASSERT_FALSE(is_identity(ids));
  std::vector<uint32_t> sorted_ids = ids;
  std::sort(sorted_ids.begin(), sorted_ids.end());
  ASSERT_TRUE(is_identity(sorted_ids)) << "not a permutation";

  const Balls3d& a = plain.balls();
  const Balls3d& b = sorted.balls();
  double worst_position = 0.0, worst_velocity = 0.0;
  for (Eigen::Index k = 0; k < b.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(ids[static_cast<size_t>(k)]);
    ASSERT_EQ(a.radius[i], b.radius[k]);
    ASSERT_EQ(a.mass[i], b.mass[k]);
    worst_position = std::max({worst_position, std::abs(a.x[i] - b.x[k]), std::abs(a.y[i] - b.y[k]),
                               std::abs(a.z[i] - b.z[k])});
    worst_velocity =
        std::max({worst_velocity, std::abs(a.vx[i] - b.vx[k]), std::abs(a.vy[i] - b.vy[k]),
                  std::abs(a.vz[i] - b.vz[k]), std::abs(a.wx[i] - b.wx[k]) * b.radius[k]});
  }
  EXPECT_LT(worst_position, 1e-12); // [m]
  EXPECT_LT(worst_velocity, 1e-9);  // [m/s]

  // The same contacts with the same forces and histories: a history lost or carried to the
  // wrong contact at a renumbering would differ by its whole size.
  const ContactModel& law = *mill.model.setup_3d->ball_ball;
  const auto in_plain = contacts_by_id(plain, law);
  const auto in_sorted = contacts_by_id(sorted, law);
  ASSERT_EQ(in_plain.size(), in_sorted.size());
  int liner_contacts = 0, pair_contacts = 0;
  for (const auto& [key, c] : in_plain) {
    const auto found = in_sorted.find(key);
    ASSERT_NE(found, in_sorted.end()) << "ball " << std::get<0>(key) << ", other "
                                      << std::get<1>(key) << ", liner " << std::get<2>(key);
    const ContactState3d& d = found->second;
    EXPECT_NEAR(c.force_normal, d.force_normal, 1e-7 * (1.0 + std::abs(c.force_normal)));
    ASSERT_EQ(c.history.size(), d.history.size());
    for (size_t h = 0; h < c.history.size(); ++h)
      EXPECT_NEAR(c.history[h], d.history[h], 1e-12 + 1e-7 * std::abs(c.history[h]));
    for (int x = 0; x < 3; ++x)
      EXPECT_NEAR(c.force_tangential[x], d.force_tangential[x], 1e-7);
    (std::get<2>(key) ? liner_contacts : pair_contacts) += 1;
  }
  EXPECT_GT(pair_contacts, 100);
  EXPECT_GT(liner_contacts, 10);
  EXPECT_NEAR(plain.ledger().dissipated_total(), sorted.ledger().dissipated_total(),
              1e-9 * plain.ledger().dissipated_total());
  EXPECT_NEAR(plain.end_wall_work(), sorted.end_wall_work(),
              1e-12 + 1e-9 * std::abs(plain.end_wall_work()));

  // The spectra count the same collisions: one whose balls moved to new slots goes on.
  const observe::SpectraResult p = plain_spectra.result();
  const observe::SpectraResult s = sorted_spectra.result();
  for (int c = 0; c < pair_class_count_3d; ++c) {
    const auto& pe = p.by_energy[static_cast<size_t>(c)];
    const auto& se = s.by_energy[static_cast<size_t>(c)];
    EXPECT_EQ(std::accumulate(pe.events.begin(), pe.events.end(), 0.0),
              std::accumulate(se.events.begin(), se.events.end(), 0.0))
        << "class " << c;
    const double energy = std::accumulate(pe.energy.begin(), pe.energy.end(), 0.0);
    EXPECT_NEAR(energy, std::accumulate(se.energy.begin(), se.energy.end(), 0.0), 1e-9 * energy)
        << "class " << c;
  }
}

TEST(Engine3dRenumber, ACheckpointKeepsTheBallsNumbers) {
  const TurningMill mill;
  Engine3d a = mill.engine(1);
  for (int k = 0; k < 400; ++k)
    a.step();
  ASSERT_FALSE(is_identity(a.ball_ids()));
  BinaryWriter out;
  a.save(out);
  Engine3d b = mill.engine(1); // numbered as the plain engine that saved the mill
  BinaryReader in(out.bytes());
  b.restore(in);
  EXPECT_EQ(a.ball_ids(), b.ball_ids());
  EXPECT_TRUE((a.balls().radius == b.balls().radius).all());
  EXPECT_TRUE((a.balls().mass == b.balls().mass).all());
  EXPECT_TRUE((a.balls().inertia == b.balls().inertia).all());
  for (int k = 0; k < 400; ++k) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.ball_ids(), b.ball_ids());
  EXPECT_TRUE((a.balls().x == b.balls().x).all() && (a.balls().vz == b.balls().vz).all() &&
              (a.balls().wy == b.balls().wy).all());
  EXPECT_EQ(a.ledger().dissipated_total(), b.ledger().dissipated_total());
}

} // namespace
} // namespace millsim::test
