#include "plugins/contact_model.hpp"

#include <array>

namespace millsim {

ContactModel::ContactModel(PluginHandle law, std::vector<double> values)
    : law_(std::move(law)), api_(law_->manifest().contact_law), values_(std::move(values)),
      prepared_(api_->prepared_size, 0.0) {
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

} // namespace millsim
