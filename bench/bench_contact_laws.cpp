// One contact law's batch evaluation, 2D against 3D: the linear law (compiled in, see
// bench_engine.cpp) on 4 096 sliding, spinning contacts in one batch; items per second are
// contacts per second. The 3D figure includes the host's turning of the tangent-vector history
// (ContactModel::evaluate_3d).
#include "plugins/contact_model.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

extern "C" const millsim_plugin_manifest* millsim_get_manifest(void);

namespace {

constexpr size_t contacts = 4096;

std::shared_ptr<const millsim::ContactModel> builtin_linear_law() {
  const auto law = std::make_shared<const millsim::Plugin>(nullptr, millsim_get_manifest(),
                                                           "built into millsim_bench");
  return std::make_shared<const millsim::ContactModel>(
      law, std::vector<double>{4.0e5, 3.0e5, 0.5, 0.6, 0.1, 0.0});
}

double index(size_t c) {
  return static_cast<double>(c);
}

// Contact c's state: overlaps, rates and sliding velocities spread over their ranges.
double fraction(size_t c) {
  return index(c) / static_cast<double>(contacts);
}

void BM_LinearLawBatch2d(benchmark::State& state) {
  const auto law = builtin_linear_law();
  std::vector<double> overlap(contacts), rate(contacts), v_t(contacts), spin(contacts),
      r_eff(contacts, 0.01), m_eff(contacts, 0.1), history(contacts, 0.0), f_n(contacts),
      f_t(contacts), torque(contacts), w_n(contacts), w_t(contacts), w_s(contacts);
  for (size_t c = 0; c < contacts; ++c) {
    overlap[c] = 1e-4 * (0.1 + fraction(c));
    rate[c] = 0.3 * std::sin(7.0 * index(c));
    v_t[c] = 0.5 * std::cos(5.0 * index(c));
    spin[c] = 20.0 * std::sin(3.0 * index(c));
  }
  millsim_contact_batch b{contacts, 1e-5, overlap.data(), rate.data(), v_t.data(), spin.data(),
                          r_eff.data(), m_eff.data(), history.data(), 1, f_n.data(),
                          f_t.data(), torque.data(), w_n.data(), w_t.data(), w_s.data()};
  for (auto _ : state) {
    law->evaluate(b);
    benchmark::DoNotOptimize(f_t.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * contacts));
}
BENCHMARK(BM_LinearLawBatch2d)->MinTime(1.0);

void BM_LinearLawBatch3d(benchmark::State& state) {
  const auto law = builtin_linear_law();
  std::vector<double> overlap(contacts), rate(contacts), normal(3 * contacts),
      v_t(3 * contacts), spin(3 * contacts), r_eff(contacts, 0.01), m_eff(contacts, 0.1),
      history(3 * contacts, 0.0), f_n(contacts), f_t(3 * contacts), torque(3 * contacts),
      w_n(contacts), w_t(contacts), w_s(contacts);
  for (size_t c = 0; c < contacts; ++c) {
    overlap[c] = 1e-4 * (0.1 + fraction(c));
    rate[c] = 0.3 * std::sin(7.0 * index(c));
    // n on a spiral over the sphere, t and w = n x t in its plane.
    const double theta = std::acos(1.0 - 2.0 * fraction(c)), phi = 2.4 * index(c);
    const double n[3] = {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta)};
    const double t[3] = {-std::sin(phi), std::cos(phi), 0.0};
    const double w[3] = {n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
                         n[0] * t[1] - n[1] * t[0]};
    for (int k = 0; k < 3; ++k) {
      normal[3 * c + k] = n[k];
      v_t[3 * c + k] = 0.5 * std::cos(5.0 * index(c)) * t[k];
      spin[3 * c + k] = 20.0 * std::sin(3.0 * index(c)) * w[k];
    }
  }
  millsim_contact_batch_3d b{contacts, 1e-5, overlap.data(), rate.data(), normal.data(),
                             v_t.data(), spin.data(), r_eff.data(), m_eff.data(),
                             history.data(), 3, f_n.data(), f_t.data(), torque.data(),
                             w_n.data(), w_t.data(), w_s.data()};
  for (auto _ : state) {
    law->evaluate_3d(b);
    benchmark::DoNotOptimize(f_t.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * contacts));
}
BENCHMARK(BM_LinearLawBatch3d)->MinTime(1.0);

} // namespace
