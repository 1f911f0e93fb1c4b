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

  // 3D contacts (ABI 1.2). has_3d(): the law offers them; the other members need it.
  bool has_3d() const { return api_3d_ != nullptr; }
  // Doubles in one row of 3D history (1 per scalar entry, 3 per tangent vector).
  size_t history_width_3d() const { return history_width_3d_; }
  // Turns the tangent-vector slots of every row into the batch's contact planes
  // (turn_history_3d), then has the law evaluate the batch. The caller passes each row as the
  // law left it at the last step (zeros for a new contact) and must not turn it itself.
  void evaluate_3d(millsim_contact_batch_3d& batch) const;
  // The ABI's rule for MILLSIM_HISTORY_TANGENT_VECTOR slots, the one place it is applied:
  // each such vector v of `row` loses its component along the unit `normal` (3 doubles) and
  // is scaled back to its former length. A zero vector stays zero, and so does one that lay
  // exactly along the normal (no direction in the plane is left to give it). Scalar slots are
  // left alone.
  void turn_history_3d(const double* normal, double* row) const;
  // A row of 3D history as the same contact keeps it with its two balls i and j swapped: each
  // double times its entry's declared parity (millsim_history_spec_3d::parity, which the
  // conformance tests check).
  void swap_history_3d(double* row) const;

  const std::vector<double>& values() const { return values_; }

private:
  PluginHandle law_;
  const millsim_contact_law_api* api_;
  std::vector<double> values_;
  std::vector<double> prepared_;
  const millsim_contact_law_3d_api* api_3d_;
  size_t history_width_3d_ = 0;
  std::vector<size_t> tangent_vector_offsets_; // first double of each tangent vector in a row
  std::vector<double> history_parity_3d_;      // +1 or -1 for each double of a row
};

// Throws PluginError, saying why and what to do, unless the contact law `law` offers 3D
// contacts; a 3D scene calls it for every law it names before building anything.
void require_contact_law_3d(const Plugin& law);

} // namespace millsim
