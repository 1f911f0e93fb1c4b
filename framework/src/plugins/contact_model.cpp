#include "plugins/contact_model.hpp"

#include "plugins/in_process_law.hpp"

#include <array>
#include <cmath>

namespace millsim {

ContactModel::ContactModel(PluginHandle law, std::vector<double> values)
    : law_(std::move(law)), api_(law_->manifest().contact_law), values_(std::move(values)),
      prepared_(api_->prepared_size, 0.0), api_3d_(law_->contact_law_3d()) {
  if (api_3d_ != nullptr) {
    for (size_t h = 0; h < api_3d_->n_history; ++h) {
      const bool vector = api_3d_->history[h].kind == MILLSIM_HISTORY_TANGENT_VECTOR;
      if (vector) tangent_vector_offsets_.push_back(history_width_3d_);
      const size_t doubles = vector ? 3 : 1;
      history_width_3d_ += doubles;
      history_parity_3d_.insert(history_parity_3d_.end(), doubles,
                                api_3d_->history[h].parity < 0 ? -1.0 : 1.0);
    }
  }
  if (values_.size() != api_->n_params) {
    throw PluginError(std::string(law_->name()) + " declares " + std::to_string(api_->n_params) +
                      " parameters but was given " + std::to_string(values_.size()));
  }
  std::array<char, 512> error{};
  if (api_->prepare(values_.data(), prepared_.data(), error.data(), error.size()) != 0) {
    throw PluginError(law_->path().string() +
                      ": prepare() refused the parameters: " + error.data() +
                      "; check the values under [contact] or fix the law's prepare()");
  }
}

TimeScales ContactModel::time_scales(double m_eff, double m_eff_tangential, double r_eff,
                                     double impact_velocity) const {
  TimeScales t{};
  api_->time_scales(prepared_.data(), m_eff, m_eff_tangential, r_eff, impact_velocity,
                    &t.contact_time, &t.critical_time_step);
  return t;
}

namespace {

// The tangent vector v (3 doubles) into the plane normal to the unit `normal`, its length kept.
inline void turn_into_plane(const double* normal, double* v) {
  const double length_sq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (length_sq == 0.0) return;
  const double along = v[0] * normal[0] + v[1] * normal[1] + v[2] * normal[2];
  for (int k = 0; k < 3; ++k)
    v[k] -= along * normal[k];
  const double turned_sq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double scale = turned_sq > 0.0 ? std::sqrt(length_sq / turned_sq) : 0.0;
  for (int k = 0; k < 3; ++k)
    v[k] *= scale;
}

} // namespace

void ContactModel::evaluate_3d(millsim_contact_batch_3d& batch) const {
  for (const size_t offset : tangent_vector_offsets_) {
    double* history = batch.history + offset;
    for (size_t c = 0; c < batch.count; ++c)
      turn_into_plane(batch.normal + 3 * c, history + c * batch.history_stride);
  }
  api_3d_->evaluate(prepared_.data(), &batch);
}

void ContactModel::turn_history_3d(const double* normal, double* row) const {
  for (const size_t offset : tangent_vector_offsets_)
    turn_into_plane(normal, row + offset);
}

void ContactModel::swap_history_3d(double* row) const {
  for (size_t k = 0; k < history_parity_3d_.size(); ++k)
    row[k] *= history_parity_3d_[k];
}

void require_contact_law_3d(const Plugin& law) {
  if (law.contact_law_3d() != nullptr) return;
  if (is_in_process(law))
    throw PluginError("contact law '" + std::string(law.name()) + "' (" + law.path().string() +
                      ") is an in-process law, and in-process laws run 2D scenes only "
                      "(model.kind = \"slice_2d\"); for a 3D scene write it as a C++ plugin "
                      "with force_3d, see docs/python-contact-laws.md");
  const auto& m = law.manifest();
  const std::string abi = std::to_string(m.abi_major) + "." + std::to_string(m.abi_minor);
  std::string why = "contact law '" + std::string(law.name()) + "' (ABI " + abi + ", " +
                    law.path().string() + ") has no 3D contacts";
  why.append(m.abi_minor < 2 ? " (ABI 1.2 added them)" : " (it defines no force_3d)");
  why.append("; it runs 2D scenes only (model.kind = \"slice_2d\"). For a 3D scene rebuild it "
             "against ABI 1.2 and give it force_3d, see docs/writing-a-contact-law.md");
  throw PluginError(why);
}

} // namespace millsim
