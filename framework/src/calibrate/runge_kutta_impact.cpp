#include "calibrate/runge_kutta_impact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace millsim {

namespace {

struct Step {
  ImpactState y;     // fifth-order solution
  ImpactState error; // fifth minus embedded fourth order
};

// One Dormand-Prince 5(4) step of length h from y (Dormand & Prince, J. Comput. Appl. Math.
// 6 (1980) 19-26). The system is autonomous.
Step dormand_prince(ScaledImpact& f, const ImpactState& y, double h) {
  auto at = [&](std::initializer_list<std::pair<double, const ImpactState*>> terms) {
    ImpactState s = y;
    for (const auto& [a, k] : terms)
      for (size_t i = 0; i < 2; ++i)
        s[i] += h * a * (*k)[i];
    return s;
  };
  const ImpactState k1 = f.derivative(y);
  const ImpactState k2 = f.derivative(at({{1.0 / 5.0, &k1}}));
  const ImpactState k3 = f.derivative(at({{3.0 / 40.0, &k1}, {9.0 / 40.0, &k2}}));
  const ImpactState k4 =
      f.derivative(at({{44.0 / 45.0, &k1}, {-56.0 / 15.0, &k2}, {32.0 / 9.0, &k3}}));
  const ImpactState k5 = f.derivative(at({{19372.0 / 6561.0, &k1},
                                          {-25360.0 / 2187.0, &k2},
                                          {64448.0 / 6561.0, &k3},
                                          {-212.0 / 729.0, &k4}}));
  const ImpactState k6 = f.derivative(at({{9017.0 / 3168.0, &k1},
                                          {-355.0 / 33.0, &k2},
                                          {46732.0 / 5247.0, &k3},
                                          {49.0 / 176.0, &k4},
                                          {-5103.0 / 18656.0, &k5}}));
  const ImpactState y5 = at({{35.0 / 384.0, &k1},
                             {500.0 / 1113.0, &k3},
                             {125.0 / 192.0, &k4},
                             {-2187.0 / 6784.0, &k5},
                             {11.0 / 84.0, &k6}});
  const ImpactState k7 = f.derivative(y5);
  // b5 - b4 for each stage
  constexpr double d1 = 35.0 / 384.0 - 5179.0 / 57600.0;
  constexpr double d3 = 500.0 / 1113.0 - 7571.0 / 16695.0;
  constexpr double d4 = 125.0 / 192.0 - 393.0 / 640.0;
  constexpr double d5 = -2187.0 / 6784.0 + 92097.0 / 339200.0;
  constexpr double d6 = 11.0 / 84.0 - 187.0 / 2100.0;
  constexpr double d7 = -1.0 / 40.0;
  Step s{y5, {}};
  for (size_t i = 0; i < 2; ++i)
    s.error[i] =
        h * (d1 * k1[i] + d3 * k3[i] + d4 * k4[i] + d5 * k5[i] + d6 * k6[i] + d7 * k7[i]);
  return s;
}

} // namespace

EventHit RungeKuttaImpact::run_until(ScaledImpact& impact, double s0, const ImpactState& y0,
                                     std::span<const ImpactEvent> events, double s_max) {
  const double atol = 0.01 * rtol_; // both components are of order one in scaled units
  double s = s0;
  double h = 1e-3; // the contact lasts about pi in scaled time
  ImpactState y = y0;
  constexpr int max_steps = 1000000;
  for (int n = 0; n < max_steps && s < s_max; ++n) {
    h = std::min(h, max_step_);
    const Step step = dormand_prince(impact, y, h);
    double err = 0.0;
    for (size_t i = 0; i < 2; ++i)
      err = std::max(err, std::abs(step.error[i]) /
                              (atol + rtol_ * std::max(std::abs(y[i]), std::abs(step.y[i]))));
    const double grow = err > 0.0 ? 0.9 * std::pow(err, -0.2) : 5.0;
    if (err > 1.0) {
      h *= std::max(0.1, grow);
      continue;
    }
    // The earliest event that crossed zero within this step, located by bisection on the
    // length of a step from its start.
    bool found = false;
    EventHit best{};
    for (const ImpactEvent e : events) {
      if (impact.event_value(e, step.y) > 0.0) continue;
      double lo = 0.0;
      double hi = h;
      ImpactState y_hi = step.y;
      for (int k = 0; k < 100 && hi - lo > 1e-15 * (s + hi); ++k) {
        const double mid = 0.5 * (lo + hi);
        const ImpactState y_mid = dormand_prince(impact, y, mid).y;
        if (impact.event_value(e, y_mid) > 0.0) {
          lo = mid;
        } else {
          hi = mid;
          y_hi = y_mid;
        }
      }
      if (!found || s + hi < best.s) best = {s + hi, y_hi, e};
      found = true;
    }
    if (found) {
      impact.commit(best.y, best.s - s);
      return best;
    }
    s += h;
    y = step.y;
    impact.commit(y, h);
    h *= std::min(5.0, grow);
  }
  throw std::runtime_error("the single contact did not reach its next event; the contact law "
                           "may never release the bodies");
}

} // namespace millsim
