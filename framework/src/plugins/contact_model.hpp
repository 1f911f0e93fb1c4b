// A contact law plugin with the constants of one material pair, ready to evaluate batches.
#pragma once

#include "plugins/plugin_registry.hpp"

#include <vector>

namespace millsim {

struct TimeScales {
  double contact_time;       // duration of a head-on impact [s]
  double critical_time_step; // largest stable explicit step [s]
};

class ContactModel {
public:
  // `values` are the law's parameters in declared order, already validated.
  ContactModel(PluginHandle law, std::vector<double> values);

  void evaluate(millsim_contact_batch& batch) const { api_->evaluate(prepared_.data(), &batch); }
  size_t history_width() const { return api_->n_history; }
  TimeScales time_scales(double m_eff, double m_eff_tangential, double r_eff,
                         double impact_velocity) const;
  const Plugin& plugin() const { return *law_; }
  const std::vector<double>& values() const { return values_; }

private:
  PluginHandle law_;
  const millsim_contact_law_api* api_;
  std::vector<double> values_;
  std::vector<double> prepared_;
};

} // namespace millsim
