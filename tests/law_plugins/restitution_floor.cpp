// Test law: a clamped linear normal spring-dashpot (frictionless) whose restitution input is
// calibrated at start-up (MILLSIM_PARAM_RESTITUTION) and whose prepare() refuses inputs below
// 0.25, inside the declared bounds: the calibration's bracket then meets trial values outside
// the law's domain on its way towards the lower bound.
#include <millsim/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace {

struct RestitutionFloor {
  static constexpr const char* name = "restitution_floor";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary = "test: clamped linear normal law refusing e < 0.25";
  static constexpr const char* reference = "test law";
  static constexpr double floor = 0.25;

  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "k_n", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"restitution", "1", "restitution of a normal impact (realised)", 0.5, 0.0, 1.0,
       MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_RESTITUTION},
  };
  static constexpr size_t history_count = 0;

  struct Prepared {
    double k_n, zeta;
  };

  static std::string prepare(const double* values, Prepared& p) {
    if (values[1] < floor)
      return "restitution input " + std::to_string(values[1]) + " is below " +
             std::to_string(floor);
    p.k_n = values[0];
    p.zeta = -std::log(values[1]) / std::numbers::pi;
    return {};
  }

  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double*,
                    millsim::sdk::ContactOutput& out) noexcept {
    const double spring = p.k_n * c.overlap;
    double damping = 2.0 * p.zeta * std::sqrt(p.k_n * c.m_eff) * c.overlap_rate;
    if (spring + damping < 0.0) damping = -spring; // clamped: never pulls
    out.force_normal = spring + damping;
    out.work_normal_damping = damping * c.overlap_rate * c.dt;
  }

  static void time_scales(const Prepared& p, double m_eff, double, double, double,
                          double& contact_time, double& critical_time_step) {
    const double omega = std::sqrt(p.k_n / m_eff);
    contact_time = std::numbers::pi / omega;
    critical_time_step = 2.0 * (std::sqrt(1.0 + p.zeta * p.zeta) - p.zeta) / omega;
  }
};

} // namespace

MILLSIM_CONTACT_LAW(RestitutionFloor)
