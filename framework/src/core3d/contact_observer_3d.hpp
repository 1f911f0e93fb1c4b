// A read-only look at every contact of a 3D step, for observers (VTK frames and the like):
// the 3D engine's counterpart of core/contact_observer.hpp. The engine calls its observer
// once per step, after the step, only when one is set: with none set, the whole cost is one
// null check per step.
#pragma once

#include "core/cell_grid.hpp"
#include "core3d/balls_3d.hpp"
#include "core3d/contact_batch_3d_buffer.hpp"

#include <cstdint>
#include <span>

namespace millsim {

// One ball-liner contact of a 3D step.
struct WallContact3d {
  uint32_t ball;
  int32_t feature; // a primitive's index, or primitive count + a vertex's index
  int32_t surface; // millsim_surface
  double cx, cy;   // contact point (middle of the overlap) in the lab's (x, y) [m]
};

// One ball-end wall contact of a whole mill's step (model mill_3d).
struct EndWallContact3d {
  uint32_t ball;
  int32_t wall;  // 0: the wall at z = 0, 1: the wall at z = length
  double cx, cy; // contact point (middle of the overlap) in the lab's (x, y) [m]
};

// The contacts of the step that just ended. Entry c of `pairs` goes with entry c of every
// array of `pair_batch` (inputs at the half-step velocities, the law's forces and the work
// it dissipated over the step; not `history`), and the same for `walls` and `wall_batch`.
// `pairs` is sorted by (i, j); `walls` by ball; `end_walls` (with `end_wall_batch`; none in a
// slab) by ball, then wall. Normals and tangential vectors are three
// doubles a contact, in the lab frame.
struct StepContacts3d {
  uint64_t step;     // steps done, this one included
  double time;       // [s], at the end of the step
  double dt;         // [s]
  double mill_angle; // [rad], the mill frame is the lab frame turned by this about +z
  double mill_omega; // [rad/s]
  double period;     // the slab's thickness along z [m]
  double length;     // the mill's length between its end walls [m]; 0 for a slab
  const Balls3d& balls;
  std::span<const uint32_t> ball_ids; // the set-up's index of each ball (Engine3d::ball_ids())
  std::span<const BallPair> pairs;
  const ContactBatch3dBuffer& pair_batch;
  std::span<const WallContact3d> walls;
  const ContactBatch3dBuffer& wall_batch;
  std::span<const EndWallContact3d> end_walls;
  const ContactBatch3dBuffer& end_wall_batch;
};

class ContactObserver3d {
public:
  virtual ~ContactObserver3d() = default;
  virtual void observe(const StepContacts3d& step) = 0;
  // Called when the engine renumbers its balls (Engine3dSetup::sort_every_rebuilds), before the
  // step whose contacts carry the new numbers: the ball in slot s moves to slot new_slot[s].
  // An observer that follows a ball or a contact from step to step renumbers what it keeps.
  virtual void renumbered(std::span<const uint32_t> /*new_slot*/) {}
};

} // namespace millsim
