// Storage behind one millsim_contact_batch, reused from step to step without allocating.
#pragma once

#include <millsim/plugin_api.h>

#include <vector>

namespace millsim {

struct ContactBatchBuffer {
  // Per-contact arrays; only the first size() entries belong to the batch. They only ever
  // grow, so that sizing the batch in the step loop neither allocates nor clears.
  std::vector<double> overlap, overlap_rate, tangential_velocity, relative_spin, r_eff, m_eff;
  std::vector<double> force_normal, force_tangential, torque_rolling;
  std::vector<double> work_normal_damping, work_tangential_damping, work_friction_slip;
  std::vector<double> history; // exactly size() x history_width; rows resize() adds are zero
  size_t history_width = 0;

  void resize(size_t n) {
    if (overlap.size() < n) {
      for (auto* v : {&overlap, &overlap_rate, &tangential_velocity, &relative_spin, &r_eff,
                      &m_eff, &force_normal, &force_tangential, &torque_rolling,
                      &work_normal_damping, &work_tangential_damping, &work_friction_slip})
        v->resize(n);
    }
    count_ = n;
    history.resize(n * history_width);
  }
  size_t size() const { return count_; }

  millsim_contact_batch view(double dt) {
    return millsim_contact_batch{count_,
                                 dt,
                                 overlap.data(),
                                 overlap_rate.data(),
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
