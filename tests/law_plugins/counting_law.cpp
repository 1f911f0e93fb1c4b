// Test law: a linear normal spring-dashpot, frictionless, whose damping ratio
// zeta = -ln e / sqrt(pi^2 + ln^2 e) realises its flagged restitution exactly (the dashpot may
// pull), so that the start-up calibration accepts the requested value at its first trial. It
// counts its prepare() calls, read through the exported counting_law_prepares(), so that a
// test can count how often the host prepares a model. It takes the parameters of the standard
// scene's [contact] table; the shear stiffness and friction are unused.
#include <millsim/sdk.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

namespace {

int64_t prepares = 0;

struct CountingLaw {
  static constexpr const char* name = "counting_law";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary = "test: linear spring-dashpot that counts prepare()";
  static constexpr const char* reference = "millsim tests";

  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "k_n", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"shear_stiffness", "N/m", "unused", 3.0e5, 0.0, millsim::sdk::unbounded, 0},
      {"restitution", "1", "restitution of a normal impact", 0.5, 0.0, 1.0,
       MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_RESTITUTION},
      {"friction", "1", "unused", 0.6, 0.0, millsim::sdk::unbounded, 0},
  };
  static constexpr size_t history_count = 0;

  struct Prepared {
    double k_n;  // [N/m]
    double zeta; // damping ratio [1]
  };

  static std::string prepare(const double* values, Prepared& p) {
    ++prepares;
    p.k_n = values[0];
    const double l = std::log(values[2]);
    p.zeta = -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
    return {};
  }

  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double*,
                    millsim::sdk::ContactOutput& out) noexcept {
    const double gamma = 2.0 * p.zeta * std::sqrt(p.k_n * c.m_eff);
    out.force_normal = p.k_n * c.overlap + gamma * c.overlap_rate;
    out.work_normal_damping = gamma * c.overlap_rate * c.overlap_rate * c.dt;
  }

  static void time_scales(const Prepared& p, double m_eff, double, double, double,
                          double& contact_time, double& critical_time_step) {
    const double omega = std::sqrt(p.k_n / m_eff);
    contact_time = std::numbers::pi / (omega * std::sqrt(1.0 - p.zeta * p.zeta));
    critical_time_step = 2.0 / omega;
  }
};

} // namespace

MILLSIM_CONTACT_LAW(CountingLaw)

extern "C" MILLSIM_EXPORT int64_t counting_law_prepares(void) { return prepares; }
