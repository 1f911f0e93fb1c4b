// Storage behind one millsim_contact_batch_3d, reused from step to step without allocating:
// the arrays of the 2D batch (core/contact_batch_buffer.hpp) with three doubles a contact for
// the vectors, and the contact normal.
#pragma once

#include "core/contact_batch_buffer.hpp"

#include <millsim/plugin_api.h>

#include <vector>

namespace millsim {

struct ContactBatch3dBuffer : ContactBatchArrays<3> {
  std::vector<double> normal; // three doubles a contact, only ever grows

  void resize(size_t n) {
    ContactBatchArrays<3>::resize(n);
    if (normal.size() < 3 * n) normal.resize(3 * n);
  }

  millsim_contact_batch_3d view(double dt) {
    return millsim_contact_batch_3d{count_,
                                    dt,
                                    overlap.data(),
                                    overlap_rate.data(),
                                    normal.data(),
                                    tangential_velocity.data(),
                                    relative_spin.data(),
                                    r_eff.data(),
                                    m_eff.data(),
                                    history.data(),
                                    history_width,
                                    force_normal.data(),
                                    force_tangential.data(),
                                    torque_rolling.data(),
                                    work_normal_damping.data(),
                                    work_tangential_damping.data(),
                                    work_friction_slip.data()};
  }
};

} // namespace millsim
