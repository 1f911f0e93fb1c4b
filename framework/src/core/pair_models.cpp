#include "core/pair_models.hpp"

#include <algorithm>
#include <stdexcept>

namespace millsim {

PairModels::PairModels(const std::vector<std::shared_ptr<const ContactModel>>& table,
                       size_t columns)
    : columns_(columns) {
  for (const auto& model : table) {
    if (!model) throw std::invalid_argument("a pair of materials has no contact model");
    auto it = std::find(models_.begin(), models_.end(), model);
    if (it == models_.end()) {
      if (models_.size() == 255) throw std::invalid_argument("more than 255 pairs of materials");
      models_.push_back(model);
      it = models_.end() - 1;
    }
    cell_.push_back(static_cast<uint8_t>(it - models_.begin()));
  }
  if (!models_.empty()) part_.history_width = models_.front()->history_width();
}

void PairModels::evaluate(millsim_contact_batch& batch, const uint8_t* model_of) {
  const size_t width = batch.history_stride;
  part_.history_width = width;
  for (size_t m = 0; m < models_.size(); ++m) {
    members_.clear();
    for (size_t c = 0; c < batch.count; ++c)
      if (model_of[c] == m) members_.push_back(static_cast<uint32_t>(c));
    if (members_.empty()) continue;
    if (members_.size() == batch.count) {
      models_[m]->evaluate(batch);
      return;
    }
    const size_t n = members_.size();
    part_.resize(n);
    for (size_t p = 0; p < n; ++p) {
      const size_t c = members_[p];
      part_.overlap[p] = batch.overlap[c];
      part_.overlap_rate[p] = batch.overlap_rate[c];
      part_.tangential_velocity[p] = batch.tangential_velocity[c];
      part_.relative_spin[p] = batch.relative_spin[c];
      part_.r_eff[p] = batch.r_eff[c];
      part_.m_eff[p] = batch.m_eff[c];
      std::copy_n(batch.history + c * width, width, part_.history.data() + p * width);
    }
    millsim_contact_batch view = part_.view(batch.dt);
    models_[m]->evaluate(view);
    for (size_t p = 0; p < n; ++p) {
      const size_t c = members_[p];
      batch.force_normal[c] = part_.force_normal[p];
      batch.force_tangential[c] = part_.force_tangential[p];
      batch.torque_rolling[c] = part_.torque_rolling[p];
      batch.work_normal_damping[c] = part_.work_normal_damping[p];
      batch.work_tangential_damping[c] = part_.work_tangential_damping[p];
      batch.work_friction_slip[c] = part_.work_friction_slip[p];
      std::copy_n(part_.history.data() + p * width, width, batch.history + c * width);
    }
  }
}

} // namespace millsim
