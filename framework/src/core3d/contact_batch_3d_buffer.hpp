// Storage behind one millsim_contact_batch_3d, reused from step to step without allocating.
#pragma once

#include <millsim/plugin_api.h>

#include <vector>

namespace millsim {

struct ContactBatch3dBuffer {
  // Per-contact arrays (vectors: three doubles a contact); only the first size() entries
  // belong to the batch. They only ever grow.
  std::vector<double> overlap, overlap_rate, r_eff, m_eff, force_normal;
  std::vector<double> work_normal_damping, work_tangential_damping, work_friction_slip;
  std::vector<double> normal, tangential_velocity, relative_spin, force_tangential,
      torque_rolling; // three doubles a contact
  std::vector<double> history; // exactly size() x history_width; rows resize() adds are zero
  size_t history_width = 0;

  void resize(size_t n) {
    if (overlap.size() < n) {
      for (auto* v : {&overlap, &overlap_rate, &r_eff, &m_eff, &force_normal, &work_normal_damping,
                      &work_tangential_damping, &work_friction_slip})
        v->resize(n);
      for (auto* v : {&normal, &tangential_velocity, &relative_spin, &force_tangential,
                      &torque_rolling})
        v->resize(3 * n);
    }
    count_ = n;
    history.resize(n * history_width);
  }
  size_t size() const { return count_; }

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

private:
  size_t count_ = 0;
};

} // namespace millsim
