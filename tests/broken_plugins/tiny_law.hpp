// A minimal valid contact law (an undamped linear spring, no friction) that the broken test
// plugins start from; each of them breaks one thing.
#pragma once

#include <millsim/sdk.hpp>

#include <cmath>
#include <numbers>
#include <string>

struct TinyLaw {
  static constexpr const char* version = "0.0.1";
  static constexpr const char* summary = "test plugin: undamped linear normal spring";
  static constexpr const char* reference = "millsim tests";
  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "normal spring constant", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
  };
  static constexpr size_t history_count = 0;
  struct Prepared {
    double k_n; // [N/m]
  };
  static std::string prepare(const double* values, Prepared& p) {
    p.k_n = values[0];
    return {};
  }
  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double*,
                    millsim::sdk::ContactOutput& out) noexcept {
    out.force_normal = p.k_n * c.overlap;
  }
  static void time_scales(const Prepared& p, double m_eff, double, double, double,
                          double& contact_time, double& critical_time_step) {
    contact_time = std::numbers::pi * std::sqrt(m_eff / p.k_n);
    critical_time_step = 2.0 * std::sqrt(m_eff / p.k_n);
  }
};

// Exports the manifest of LAW after `EDIT` (a statement on `manifest`) has broken it.
#define TINY_LAW_MANIFEST(LAW, EDIT)                                                               \
  extern "C" MILLSIM_EXPORT const millsim_plugin_manifest* millsim_get_manifest(void) {            \
    static millsim_plugin_manifest manifest = ::millsim::sdk::make_manifest<LAW>(                  \
        MILLSIM_KIND_CONTACT_LAW, &::millsim::sdk::ContactLawAdapter<LAW>::api, nullptr);          \
    manifest.toolchain = ::millsim::sdk::toolchain();                                              \
    EDIT;                                                                                          \
    return &manifest;                                                                              \
  }
