// millsim plugin SDK: turns a small C++ struct into a plugin that speaks ABI v1.
//
// A contact law is a struct with
//   static constexpr const char* name, version, summary, reference;
//   static constexpr millsim_param_spec params[];      // the scene keys it reads
//   static constexpr millsim_history_spec history[];   // per-contact memory (may be empty:
//                                                      // then define history_count = 0)
//   struct Prepared { double ...; };                   // constants of one material pair
//   static std::string prepare(const double* values, Prepared&);   // "" or an error
//   static void force(const Prepared&, const millsim::sdk::ContactInput&, double* history,
//                     millsim::sdk::ContactOutput&) noexcept;
//   static void time_scales(const Prepared&, double m_eff, double m_eff_tangential,
//                           double r_eff, double impact_velocity,
//                           double& contact_time, double& critical_time_step);
// followed by MILLSIM_CONTACT_LAW(TheStruct) at namespace scope.
//
// A liner geometry is a struct with name, version, summary, reference, params[] and
//   static std::string build(const double* values, double shell_radius,
//                            std::vector<millsim_primitive>& outline);
// followed by MILLSIM_GEOMETRY(TheStruct).
#pragma once

#include <millsim/plugin_api.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace millsim::sdk {

inline constexpr double unbounded = std::numeric_limits<double>::infinity();

// One contact as a law sees it (see plugin_api.h for the conventions).
struct ContactInput {
  double overlap;             // delta_n [m]
  double overlap_rate;        // d(delta_n)/dt [m/s]
  double tangential_velocity; // v_t [m/s]
  double relative_spin;       // [rad/s]
  double r_eff;               // [m]
  double m_eff;               // [kg]
  double dt;                  // [s]
};

struct ContactOutput {
  double force_normal = 0.0;            // [N]
  double force_tangential = 0.0;        // [N]
  double torque_rolling = 0.0;          // [N m]
  double work_normal_damping = 0.0;     // [J]
  double work_tangential_damping = 0.0; // [J]
  double work_friction_slip = 0.0;      // [J]
};

inline void write_error(const std::string& message, char* error, size_t error_size) {
  if (error == nullptr || error_size == 0) return;
  const size_t n = std::min(message.size(), error_size - 1);
  std::memcpy(error, message.data(), n);
  error[n] = '\0';
}

inline const char* toolchain() {
#if defined(__clang__)
  return "clang " __clang_version__;
#elif defined(__GNUC__)
  return "gcc " __VERSION__;
#else
  return "unknown compiler";
#endif
}

template <class Law> constexpr size_t history_count() {
  if constexpr (requires { Law::history_count; }) {
    return Law::history_count;
  } else {
    return std::size(Law::history);
  }
}

template <class Law> constexpr const millsim_history_spec* history_specs() {
  if constexpr (history_count<Law>() == 0) {
    return nullptr;
  } else {
    return Law::history;
  }
}

template <class Law> struct ContactLawAdapter {
  using Prepared = typename Law::Prepared;
  static_assert(std::is_trivially_copyable_v<Prepared> && sizeof(Prepared) % sizeof(double) == 0,
                "Prepared must be a plain struct of doubles");

  static int prepare(const double* values, double* prepared, char* error, size_t error_size) {
    try {
      Prepared p{};
      const std::string message = Law::prepare(values, p);
      if (!message.empty()) {
        write_error(message, error, error_size);
        return 1;
      }
      std::memcpy(prepared, &p, sizeof(Prepared));
      return 0;
    } catch (const std::exception& e) {
      write_error(e.what(), error, error_size);
      return 1;
    }
  }

  static void evaluate(const double* prepared, millsim_contact_batch* b) {
    Prepared p;
    std::memcpy(&p, prepared, sizeof(Prepared));
    for (size_t c = 0; c < b->count; ++c) {
      const ContactInput in{b->overlap[c],
                            b->overlap_rate[c],
                            b->tangential_velocity[c],
                            b->relative_spin[c],
                            b->r_eff[c],
                            b->m_eff[c],
                            b->dt};
      ContactOutput out;
      Law::force(p, in, b->history + c * b->history_stride, out);
      b->force_normal[c] = out.force_normal;
      b->force_tangential[c] = out.force_tangential;
      b->torque_rolling[c] = out.torque_rolling;
      b->work_normal_damping[c] = out.work_normal_damping;
      b->work_tangential_damping[c] = out.work_tangential_damping;
      b->work_friction_slip[c] = out.work_friction_slip;
    }
  }

  static void time_scales(const double* prepared, double m_eff, double m_eff_tangential,
                          double r_eff, double impact_velocity, double* contact_time,
                          double* critical_time_step) {
    Prepared p;
    std::memcpy(&p, prepared, sizeof(Prepared));
    Law::time_scales(p, m_eff, m_eff_tangential, r_eff, impact_velocity, *contact_time,
                     *critical_time_step);
  }

  static constexpr millsim_contact_law_api api{std::size(Law::params),
                                               Law::params,
                                               history_count<Law>(),
                                               history_specs<Law>(),
                                               sizeof(Prepared) / sizeof(double),
                                               &prepare,
                                               &evaluate,
                                               &time_scales};
};

template <class Geometry> struct GeometryAdapter {
  static int64_t build(const double* values, double shell_radius, millsim_primitive* out,
                       size_t capacity, char* error, size_t error_size) {
    try {
      std::vector<millsim_primitive> outline;
      const std::string message = Geometry::build(values, shell_radius, outline);
      if (!message.empty()) {
        write_error(message, error, error_size);
        return -1;
      }
      std::copy_n(outline.begin(), std::min(capacity, outline.size()), out);
      return static_cast<int64_t>(outline.size());
    } catch (const std::exception& e) {
      write_error(e.what(), error, error_size);
      return -1;
    }
  }

  static constexpr millsim_geometry_api api{std::size(Geometry::params), Geometry::params, &build};
};

template <class Plugin>
constexpr millsim_plugin_manifest make_manifest(int32_t kind, const millsim_contact_law_api* law,
                                                const millsim_geometry_api* geometry) {
  return millsim_plugin_manifest{MILLSIM_ABI_MAJOR,
                                 MILLSIM_ABI_MINOR,
                                 sizeof(millsim_plugin_manifest),
                                 sizeof(millsim_param_spec),
                                 sizeof(millsim_history_spec),
                                 sizeof(millsim_contact_batch),
                                 sizeof(millsim_contact_law_api),
                                 sizeof(millsim_primitive),
                                 sizeof(millsim_geometry_api),
                                 nullptr,
                                 kind,
                                 Plugin::name,
                                 Plugin::version,
                                 Plugin::summary,
                                 Plugin::reference,
                                 law,
                                 geometry};
}

} // namespace millsim::sdk

#if defined(_WIN32)
#define MILLSIM_EXPORT __declspec(dllexport)
#else
#define MILLSIM_EXPORT __attribute__((visibility("default")))
#endif

// Exports the manifest of a contact law struct (see the top of this file).
#define MILLSIM_CONTACT_LAW(LAW)                                                                   \
  extern "C" MILLSIM_EXPORT const millsim_plugin_manifest* millsim_get_manifest(void) {            \
    static millsim_plugin_manifest manifest = ::millsim::sdk::make_manifest<LAW>(                  \
        MILLSIM_KIND_CONTACT_LAW, &::millsim::sdk::ContactLawAdapter<LAW>::api, nullptr);          \
    manifest.toolchain = ::millsim::sdk::toolchain();                                              \
    return &manifest;                                                                              \
  }

// Exports the manifest of a liner geometry struct (see the top of this file).
#define MILLSIM_GEOMETRY(GEOMETRY)                                                                 \
  extern "C" MILLSIM_EXPORT const millsim_plugin_manifest* millsim_get_manifest(void) {            \
    static millsim_plugin_manifest manifest = ::millsim::sdk::make_manifest<GEOMETRY>(             \
        MILLSIM_KIND_GEOMETRY, nullptr, &::millsim::sdk::GeometryAdapter<GEOMETRY>::api);          \
    manifest.toolchain = ::millsim::sdk::toolchain();                                              \
    return &manifest;                                                                              \
  }
