// The 2D DEM engine: discs in a turning liner, one time step at a time.
#pragma once

#include "core/balls.hpp"
#include "core/binary_io.hpp"
#include "core/cell_grid.hpp"
#include "core/constants.hpp"
#include "core/contact_batch_buffer.hpp"
#include "core/contact_observer.hpp"
#include "core/energy_ledger.hpp"
#include "core/instability.hpp"
#include "core/liner.hpp"
#include "core/liner_history.hpp"
#include "core/pair_models.hpp"
#include "plugins/contact_model.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace millsim {

struct EngineSetup {
  Balls balls;
  std::vector<millsim_primitive> liner; // closed outline in the mill frame; empty: no walls
  std::shared_ptr<const ContactModel> ball_ball;
  std::shared_ptr<const ContactModel> ball_liner;
  // Bodies of several materials: each ball's and the model of each pair (its models use the
  // laws of ball_ball and ball_liner, with other values). Empty: ball_ball and ball_liner
  // for every contact.
  ContactMaterials materials;
  double time_step = 1e-5;                   // [s]
  std::array<double, 2> gravity{0.0, -standard_gravity}; // [m/s^2]
  double domain_half_extent = 0.0;           // [m] broad-phase grid; 0: the liner's outer radius
};

// One contact as it stood after the last step (for tests and diagnostics).
struct ContactState {
  uint32_t ball;
  int32_t other; // the other ball, or the liner feature
  bool liner;
  double overlap;          // [m]
  double force_normal;     // [N]
  double force_tangential; // [N]
  std::vector<double> history;
};

class Engine {
public:
  explicit Engine(EngineSetup setup);

  // Angular velocity of the liner, counter-clockwise positive [rad/s].
  void set_mill_speed(double omega) { mill_omega_ = omega; }
  double mill_speed() const { return mill_omega_; }

  // Velocity Verlet (kick-drift-kick); contact damping sees the half-step velocities.
  // Throws InstabilityError as soon as a contact law returns a non-finite value, before it
  // reaches the state (the constructor, which computes the first forces, too).
  void step();

  double time() const { return time_; }
  double mill_angle() const { return mill_angle_; } // [rad]
  uint64_t steps() const { return steps_; }
  double time_step() const { return dt_; }
  const std::array<double, 2>& gravity() const { return gravity_; } // [m/s^2]
  Balls& balls() { return balls_; }
  const Balls& balls() const { return balls_; }
  const EnergyLedger& ledger() const { return ledger_; }
  const Liner* liner() const { return liner_ ? &*liner_ : nullptr; }

  double kinetic_energy() const;   // translation and rotation [J]
  double potential_energy() const; // gravity, zero at the origin [J]
  std::vector<ContactState> contacts() const;
  // Largest overlap seen since the last call, as a fraction of the smaller radius.
  double take_max_overlap_ratio();
  // Everything that changes from step to step (state, forces of the last step, contact
  // histories, ledger), for checkpoints. restore() expects an engine built from the same
  // set-up and throws std::runtime_error when the data does not fit it.
  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

  // Empty while the state is sane; otherwise what went wrong (non-finite values, a ball
  // outside the mill, or a ball pushed halfway into another).
  std::string instability() const;

  // Called after every step with that step's contacts; null (the default): no observer.
  // The observer must outlive the engine or be unset first.
  void set_observer(ContactObserver* observer) { observer_ = observer; }

private:
  // Forces of the current state; `elapsed` [s] is the time the contact springs and the
  // energy ledger advance by (0 for the initial state).
  void compute_forces(double elapsed);
  void build_neighbours();
  void ball_ball_forces(double elapsed);
  // ball_ball_forces for a law whose history is `Width` doubles wide, known at compile time
  // for the common widths (any_width: read from the batch).
  static constexpr size_t any_width = SIZE_MAX;
  template <size_t Width> void ball_ball_forces_of_width(double elapsed);
  // Its three passes: which listed pairs touch (how many), the law's inputs of those, the
  // law's outputs onto the balls and the ledger.
  template <size_t Width> size_t select_touching_pairs();
  template <size_t Width> void fill_pair_batch(size_t n);
  template <size_t Width> void apply_pair_forces(millsim_contact_batch view);
  bool wall_list_turned() const;
  void build_wall_candidates();
  void ball_liner_forces(double elapsed);
  void carry_wall_histories(size_t first, size_t old_begin, size_t old_end);
  // Half a kick of the velocities, then with `drift` the drift of the positions by dt.
  void kick(double half_dt, bool drift);
  // The law evaluation of this step's ball-ball and ball-liner batches: one model, or each
  // contact's by its bodies' materials.
  void use_materials(const ContactMaterials& materials);
  void evaluate_ball_ball(millsim_contact_batch& batch);
  void evaluate_ball_liner(millsim_contact_batch& batch);

  Balls balls_;
  // 1 / mass and 1 / inertia: the masses are fixed when the engine is built.
  Eigen::ArrayXd inverse_mass_, inverse_inertia_;
  Eigen::ArrayXd fx_, fy_, torque_;
  std::optional<Liner> liner_;
  std::shared_ptr<const ContactModel> ball_ball_;
  std::shared_ptr<const ContactModel> ball_liner_;
  // Several materials: each ball's, the models of the pair classes (row: the ball's material;
  // column: the other ball's, or shell 0 / lifter 1).
  std::vector<uint8_t> ball_material_;
  PairModels<ContactBatchBuffer> ball_ball_models_, ball_liner_models_;
  double dt_;
  std::array<double, 2> gravity_;
  double mill_omega_ = 0.0;
  double mill_angle_ = 0.0;
  double time_ = 0.0;
  uint64_t steps_ = 0;
  double escape_radius_;
  double max_overlap_ratio_ = 0.0;
  EnergyLedger ledger_;

  // Verlet list: pairs closer than their radii plus `skin_`, rebuilt from the cell grid
  // once some ball has moved half the skin since the last build.
  bool neighbours_stale() const;
  double skin_;
  Eigen::ArrayXd inflated_radius_, x_at_build_, y_at_build_;
  CellGrid grid_;
  std::vector<BallPair> neighbours_;
  // What a listed pair's contact needs that does not change between steps, computed when
  // the list is built: effective radius and mass, 1 / the smaller radius.
  struct PairConstants {
    double r_eff, m_eff, inverse_min_radius;
  };
  std::vector<PairConstants> neighbour_constants_;
  std::vector<double> neighbour_reach_squared_; // (r_i + r_j)^2 of each listed pair [m^2]
  // The history of each listed pair's contact (zero while it does not touch), list order.
  std::vector<double> neighbour_history_;
  std::vector<uint32_t> contact_slots_; // list index of each contact of this step
  std::vector<BallPair> pairs_, previous_pairs_;
  ContactBatchBuffer pair_batch_;
  std::vector<double> pair_nx_, pair_ny_;
  std::vector<double> previous_pair_history_;

  struct WallKey {
    uint32_t ball;
    int32_t feature;
  };
  // Wall list: the balls that may touch the liner before the list is rebuilt (with the
  // Verlet list, or once the liner has turned half a skin at its outer radius), ascending,
  // and the primitives each may touch: wall_candidates_[start[w], start[w + 1]).
  std::vector<uint32_t> wall_balls_, wall_candidate_start_;
  std::vector<int32_t> wall_candidates_;
  double wall_list_angle_ = 0.0; // mill angle when the wall list was built [rad]
  std::vector<WallContact> walls_, previous_walls_;
  std::vector<LinerTouch> touches_;
  ContactBatchBuffer wall_batch_;
  std::vector<double> previous_wall_history_;
  LinerHistoryCarry carry_liner_histories_;

  ContactObserver* observer_ = nullptr;
  void notify_observer();
};

} // namespace millsim
