// The 3D DEM engine: spheres in a slab of the mill, periodic along the axis z, or in the whole
// mill between two flat end walls at z = 0 and z = length that turn with the shell; inside
// the liner's cross-section extruded along z; one time step at a time.
#pragma once

#include "core/binary_io.hpp"
#include "core/cell_grid.hpp"
#include "core/constants.hpp"
#include "core/energy_ledger.hpp"
#include "core/engine.hpp"
#include "core/liner.hpp"
#include "core/liner_history.hpp"
#include "core/pair_models.hpp"
#include "core3d/balls_3d.hpp"
#include "core3d/contact_batch_3d_buffer.hpp"
#include "core3d/contact_observer_3d.hpp"
#include "core3d/periodic_grid.hpp"
#include "plugins/contact_model.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace millsim {

struct Engine3dSetup {
  Balls3d balls;
  std::vector<millsim_primitive> liner; // closed outline of the cross-section, mill frame
  std::shared_ptr<const ContactModel> ball_ball;
  std::shared_ptr<const ContactModel> ball_liner;
  // Bodies of several materials, as EngineSetup::materials (models with a 3D evaluate).
  ContactMaterials materials;
  double time_step = 1e-5;                                    // [s]
  std::array<double, 3> gravity{0.0, -standard_gravity, 0.0}; // [m/s^2]
  double period = 0.0;             // slab thickness along z [m]; balls wrap into [0, period)
  // The whole mill's length between its end walls at z = 0 and z = length [m] (the
  // model "mill_3d"); 0: a periodic slab of thickness `period`, which is then ignored.
  double length = 0.0;
  double domain_half_extent = 0.0; // [m] broad-phase grid in (x, y); 0: the liner's outer radius
  // Every this many rebuilds of the neighbour list (the first included) the engine renumbers
  // the balls in the grid's cell order (engine_3d_renumber.cpp), so that the balls a contact
  // pass reads one after the other lie near each other in memory; 0: never, the balls keep
  // the set-up's order. The physics is the same; the sums' order, and so the last bits, not.
  int sort_every_rebuilds = 0;
};

// An end wall as a contact's `other` below: -1 for the wall at z = 0, -2 at z = length.
inline int32_t end_wall_feature(int32_t wall) { return -1 - wall; }

// One contact as it stood after the last step (for tests and diagnostics).
struct ContactState3d {
  uint32_t ball;
  int32_t other; // the other ball, the liner feature, or an end wall (end_wall_feature())
  bool liner;
  double overlap;      // [m]
  double force_normal; // [N]
  std::array<double, 3> normal;
  std::array<double, 3> force_tangential; // [N]
  std::vector<double> history;
};

class Engine3d {
public:
  // Throws PluginError when a law has no 3D evaluate (require_contact_law_3d) and
  // std::invalid_argument when the slab is too thin for the minimum image (minimum_period())
  // or the mill shorter than its largest ball.
  explicit Engine3d(Engine3dSetup setup);

  // The thinnest slab the engine accepts for these balls [m]: twice the reach of the
  // neighbour list (largest diameter + skin), so that a pair touches through one image at
  // most and the minimum image finds it.
  static double minimum_period(const Balls3d& balls);
  // The broad phase's period for a mill of `length` [m] with end walls. The contact search is
  // the periodic one (one code path for both models, tested against brute force), with a
  // period longer than the mill by minimum_period(), twice the list's reach: as no centre
  // leaves [0, length] (a ball deeper in a wall than its radius is a blow-up), two balls'
  // axial separation through an image is at least twice the reach, so no pair is ever found
  // through the boundary and the minimum image of every listed pair is its plain separation.
  static double bounded_period(double length, const Balls3d& balls);

  // Angular velocity of the liner about +z, counter-clockwise positive [rad/s].
  void set_mill_speed(double omega) { mill_omega_ = omega; }
  double mill_speed() const { return mill_omega_; }

  // Velocity Verlet (kick-drift-kick), as the 2D engine; throws InstabilityError as soon as
  // a law returns a non-finite value.
  void step();

  double time() const { return time_; }
  double mill_angle() const { return mill_angle_; } // [rad]
  uint64_t steps() const { return steps_; }
  double time_step() const { return dt_; }
  // The period of the broad phase along z [m]: the slab's thickness, or for a mill with end
  // walls its length plus minimum_period() (bounded_period()).
  double period() const { return period_; }
  // The mill's length between its end walls [m]; 0 for a periodic slab.
  double length() const { return length_; }
  bool has_end_walls() const { return length_ > 0.0; }
  // Work the end walls did on the charge, mill speed x the torque of their contact forces
  // about the axis, integrated [J]; part of ledger().liner_work.
  double end_wall_work() const { return end_wall_work_; }
  const std::array<double, 3>& gravity() const { return gravity_; }
  // The balls in the engine's order: the set-up's, or after a renumbering (sort_every_rebuilds)
  // the cell order; ball_ids()[k] is the set-up's index of the ball in slot k.
  Balls3d& balls() { return balls_; }
  const Balls3d& balls() const { return balls_; }
  const std::vector<uint32_t>& ball_ids() const { return ball_ids_; }
  uint64_t neighbour_rebuilds() const { return neighbour_rebuilds_; }
  const EnergyLedger& ledger() const { return ledger_; }
  const Liner* liner() const { return liner_ ? &*liner_ : nullptr; }
  int grid_cells_along_z() const { return grid_.cells_along_z(); }

  double kinetic_energy() const;   // translation and rotation [J]
  double potential_energy() const; // gravity, zero at the origin [J]
  std::vector<ContactState3d> contacts() const;
  double take_max_overlap_ratio();
  // Empty while the state is sane; otherwise what went wrong.
  std::string instability() const;

  // Everything that changes from step to step (state, forces of the last step, the Verlet
  // list with its histories, the last step's contacts, ledger), so that a restored engine
  // steps on bit for bit as the saved one would (engine_3d_checkpoint.cpp). restore()
  // expects an engine built from the same set-up and throws std::runtime_error when the
  // data does not fit it.
  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

  // Called after every step with that step's contacts; null (the default): no observer.
  // The observer must outlive the engine or be unset first.
  void set_observer(ContactObserver3d* observer) { observer_ = observer; }

private:
  void compute_forces(double elapsed);
  bool neighbours_stale() const;
  void build_neighbours();
  // The balls into new slots: the ball in slot from[k] moves to slot k (engine_3d_renumber.cpp).
  // sort_balls() renumbers them in cell order, with the last step's contacts and histories
  // that the next step carries on, and tells the observer; renumber_ball_constants() moves
  // what a ball keeps from the set-up (size, mass, material, id) only.
  void sort_balls();
  void renumber_ball_constants(const std::vector<uint32_t>& from);
  // What each listed pair keeps while the list lasts (from the list and the positions it was
  // built at; also after restore()).
  void derive_neighbour_constants();
  // The ball-ball forces in three passes: which listed pairs touch (how many; the rest
  // forget their history), the law's inputs of those, the law's outputs onto the balls;
  // compiled for the common history widths (3: a tangent vector; 4: and a scalar).
  void ball_ball_forces(double elapsed);
  template <size_t Width> void ball_ball_forces_of_width(double elapsed);
  template <size_t Width> size_t select_touching_pairs();
  template <size_t Width> void fill_pair_batch(size_t n);
  template <size_t Width> void apply_pair_forces(size_t n);
  // Adds a contact's force f (sign +1) or its reaction (sign -1) to ball i, with the torque
  // of its tangential force at the contact point a [m] from the centre, -a n x F_t given as
  // n_x_ft, and the rolling torque (times sign).
  void add_contact_to_ball(uint32_t i, const double* f, double a, const double* n_x_ft,
                           const double* roll, double sign);
  // The balls near the liner and the primitives each can reach, as the 2D engine's wall list
  // (rebuilt with the Verlet list and whenever the liner has turned half a skin).
  bool wall_list_turned() const;
  void build_wall_candidates();
  // The ball-liner forces: the batch of every ball's liner contacts (fill_liner_contact: the
  // law's inputs of contact c of ball i), then the law's outputs onto the balls.
  void ball_liner_forces(double elapsed);
  void fill_liner_batch();
  void fill_liner_contact(size_t c, uint32_t i, const LinerTouch& touch, double cos_a,
                          double sin_a);
  void apply_liner_forces(double elapsed);
  // The law evaluation of this step's batches: one model, or each contact's by its bodies'
  // materials (as the 2D engine).
  void use_materials(const ContactMaterials& materials);
  void evaluate_ball_ball(millsim_contact_batch_3d& batch);
  void evaluate_ball_liner(millsim_contact_batch_3d& batch);
  // The end walls' forces (engine_3d_end_walls.cpp), with the ball-liner law: the batch of
  // every ball's end-wall contacts with their histories, then the law's outputs onto the
  // balls, their dissipation booked as ball_end_wall and their torque's work as liner work.
  void end_wall_forces(double elapsed);
  void fill_end_wall_batch();
  void fill_end_wall_contact(size_t c, uint32_t i, int wall, double overlap);
  void apply_end_wall_forces(double elapsed);
  void kick(double half_dt, bool drift);
  void restore_ball_order(const std::vector<uint32_t>& saved_ids);
  void check_restored() const;

  Balls3d balls_;
  Eigen::ArrayXd inverse_mass_, inverse_inertia_;
  Eigen::ArrayXd fx_, fy_, fz_, tx_, ty_, tz_;
  std::optional<Liner> liner_;
  std::shared_ptr<const ContactModel> ball_ball_;
  std::shared_ptr<const ContactModel> ball_liner_;
  std::vector<uint8_t> ball_material_;
  std::vector<uint32_t> ball_ids_; // the set-up's index of the ball in each slot
  int sort_every_rebuilds_;
  uint64_t neighbour_rebuilds_ = 0;
  std::vector<uint32_t> cell_order_; // scratch of sort_balls()
  PairModels<ContactBatch3dBuffer> ball_ball_models_, ball_liner_models_;
  double dt_;
  std::array<double, 3> gravity_;
  double period_, inverse_period_;
  double length_; // 0: a periodic slab
  double mill_omega_ = 0.0;
  double mill_angle_ = 0.0;
  double time_ = 0.0;
  uint64_t steps_ = 0;
  double escape_radius_;
  double max_overlap_ratio_ = 0.0;
  EnergyLedger ledger_;

  // Verlet list from the periodic grid, rebuilt once a ball has moved half the skin; each
  // listed pair keeps its contact's history in its own row, carried across rebuilds.
  double skin_;
  Eigen::ArrayXd inflated_radius_, x_at_build_, y_at_build_, z_at_build_;
  PeriodicGrid grid_;
  std::vector<BallPair> neighbours_;
  // Per listed pair: (r_i + r_j)^2, the axial image shift that the minimum image subtracts
  // (period x the nearest integer of dz / period at the build: it cannot change for a pair
  // while it touches, as the slab is at least twice the list's reach), r_eff and m_eff.
  struct PairConstants3d {
    double reach_squared, z_shift, r_eff, m_eff;
  };
  std::vector<PairConstants3d> neighbour_constants_;
  std::vector<double> neighbour_history_;
  std::vector<uint32_t> contact_slots_;
  std::vector<BallPair> pairs_, previous_pairs_;
  ContactBatch3dBuffer pair_batch_;
  std::vector<double> previous_pair_history_;

  std::vector<WallContact3d> walls_, previous_walls_;
  std::vector<LinerTouch> touches_;
  std::vector<uint32_t> wall_balls_;           // ascending
  std::vector<uint32_t> wall_candidate_start_; // candidates of wall_balls_[w]: [start[w], start[w+1])
  std::vector<int32_t> wall_candidates_;
  double wall_list_angle_ = 0.0;
  bool wall_list_valid_ = false;
  ContactBatch3dBuffer wall_batch_;
  std::vector<double> previous_wall_history_;
  LinerHistoryCarry carry_liner_histories_;
  ContactObserver3d* observer_ = nullptr;
  void notify_observer() const;

  // A ball's contact with an end wall (0 at z = 0, 1 at z = length), sorted by ball, then
  // wall; its tangential history passes to the same ball's contact with the same wall at the
  // next step (the walls are flat: nothing to slide over to), and is forgotten when it ends.
  using EndWallContact = EndWallContact3d; // observers see them as they are
  std::vector<EndWallContact> ends_, previous_ends_;
  ContactBatch3dBuffer end_batch_;
  std::vector<double> previous_end_history_;
  double end_wall_work_ = 0.0;
};

// Always inlined: a call per contact costs more than its arithmetic.
[[gnu::always_inline]] inline void Engine3d::add_contact_to_ball(uint32_t i, const double* f,
                                                                  double a, const double* n_x_ft,
                                                                  const double* roll,
                                                                  double sign) {
  fx_[i] += sign * f[0], fy_[i] += sign * f[1], fz_[i] += sign * f[2];
  // Torque of F_t at the contact point: -a n x F_t (the normal force has none).
  tx_[i] += -a * n_x_ft[0] + sign * roll[0];
  ty_[i] += -a * n_x_ft[1] + sign * roll[1];
  tz_[i] += -a * n_x_ft[2] + sign * roll[2];
}

} // namespace millsim
