// millsim plugin SDK: turns a small C++ struct into a plugin that speaks ABI v1.
//
// A contact law is a struct with
//   static constexpr const char* name, version, summary, reference;
//   static constexpr millsim_param_spec params[];      // the scene keys it reads
//   static constexpr millsim_history_spec history[];   // per-contact memory (may be empty:
//                                                      // then define history_count = 0)
//   struct Prepared { double ...; };                   // constants of one material pair
//   static std::string prepare(const double* values, Prepared&);   // "" or an error
//   static void force(const Prepared&, const millsim::sdk::ContactInput&, double* history_row,
//                     millsim::sdk::ContactOutput&) noexcept;
//   static void time_scales(const Prepared&, double m_eff, double m_eff_tangential,
//                           double r_eff, double impact_velocity,
//                           double& contact_time, double& critical_time_step);
// followed by MILLSIM_CONTACT_LAW(TheStruct) at namespace scope.
//
// For 3D scenes (ABI 1.2) the same struct may add
//   static constexpr millsim_history_spec_3d history_3d[];  // 3D memory (history_3d_count = 0
//                                                          // when empty); a row is as wide
//                                                          // as its entries: 1 double for
//                                                          // SCALAR, 3 for TANGENT_VECTOR
//   static void force_3d(const Prepared&, const millsim::sdk::ContactInput3d&,
//                        double* history_row, millsim::sdk::ContactOutput3d&) noexcept;
// and the manifest then offers contact_law_3d (params, prepare() and time_scales() shared);
// without force_3d it is null and a 3D scene refuses the law. The host has turned every
// TANGENT_VECTOR slot into the current contact plane before force_3d sees it.
//
// Materials (ABI 1.3): a parameter flagged MILLSIM_PARAM_MATERIAL is a property of one body's
// material, which the host combines for a pair by its MILLSIM_PARAM_COMBINE rule. A law whose
// pair values couple parameters may add instead
//   static std::string combine_materials(const double* a, const double* b, double* pair);
// writing all of `pair` (values in params order) and returning "" or an error.
//
// A liner geometry is a struct with name, version, summary, reference, params[] and
//   static std::string build(const double* values, double shell_radius,
//                            std::vector<millsim_primitive>& outline);
// followed by MILLSIM_GEOMETRY(TheStruct).
#pragma once

#include <millsim/plugin_api.h>
#include <millsim/sdk_params.hpp>
#include <millsim/sdk_vec3.hpp>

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

// On x86-64 with GCC, or clang from version 14, the batch loop is compiled twice and the
// loader picks the AVX2 copy where the processor has it. AVX2 without FMA computes every
// contact with the same operations as the generic copy, so the results do not depend on the
// machine.
#if defined(__x86_64__) &&                                                                         \
    ((defined(__clang__) && __clang_major__ >= 14) || (defined(__GNUC__) && !defined(__clang__)))
#define MILLSIM_SDK_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MILLSIM_SDK_VECTOR_CLONES
#endif

// The 3D batch loop with the law's force_3d and its helpers inlined into it, so that the
// loop keeps its restrict arrays and can be vectorised (GCC left them out of line). GCC
// only: clang refuses flatten beside target_clones.
#if defined(__GNUC__) && !defined(__clang__)
#define MILLSIM_SDK_FLATTEN __attribute__((flatten))
#else
#define MILLSIM_SDK_FLATTEN
#endif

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

// One 3D contact as a law sees it (see millsim_contact_batch_3d in plugin_api.h). A contact
// whose vectors all lie along t = z x n, with the spin along z, is the 2D ContactInput with
// tangential_velocity = v_t t and relative_spin = (0, 0, omega).
struct ContactInput3d {
  double overlap;           // delta_n [m]
  double overlap_rate;      // d(delta_n)/dt [m/s]
  Vec3 normal;              // n, unit, from j to i [1]
  Vec3 tangential_velocity; // velocity of i's contact point relative to j's, in the plane [m/s]
  Vec3 relative_spin;       // omega_i - omega_j [rad/s]
  double r_eff;             // [m]
  double m_eff;             // [kg]
  double dt;                // [s]
};

struct ContactOutput3d {
  double force_normal = 0.0;            // F_n on i along n [N]
  Vec3 force_tangential;                // F_t on i, in the contact plane [N]
  Vec3 torque_rolling;                  // extra torque on i; j gets the opposite [N m]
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

template <class Law> constexpr bool has_force_3d() {
  return requires { &Law::force_3d; };
}

template <class Law> constexpr size_t history_3d_count() {
  if constexpr (requires { Law::history_3d_count; }) {
    return Law::history_3d_count;
  } else if constexpr (requires { Law::history_3d; }) {
    return std::size(Law::history_3d);
  } else {
    return 0;
  }
}

template <class Law> constexpr const millsim_history_spec_3d* history_3d_specs() {
  if constexpr (history_3d_count<Law>() == 0) {
    return nullptr;
  } else {
    return Law::history_3d;
  }
}

// Doubles in one row of 3D history: 1 per SCALAR entry, 3 per TANGENT_VECTOR entry.
template <class Law> constexpr size_t history_width_3d() {
  size_t width = 0;
  if constexpr (history_3d_count<Law>() > 0) {
    for (const millsim_history_spec_3d& h : Law::history_3d)
      width += h.kind == MILLSIM_HISTORY_TANGENT_VECTOR ? 3 : 1;
  }
  return width;
}

template <class Law> constexpr bool history_3d_kinds_valid() {
  if constexpr (history_3d_count<Law>() > 0) {
    for (const millsim_history_spec_3d& h : Law::history_3d)
      if (h.kind != MILLSIM_HISTORY_SCALAR && h.kind != MILLSIM_HISTORY_TANGENT_VECTOR) return false;
  }
  return true;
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
    if (b->history_stride == history_count<Law>()) { // rows back to back, as the host sends
      evaluate_packed(p, b->count, b->dt, b->overlap, b->overlap_rate, b->tangential_velocity,
                      b->relative_spin, b->r_eff, b->m_eff, b->history, b->force_normal,
                      b->force_tangential, b->torque_rolling, b->work_normal_damping,
                      b->work_tangential_damping, b->work_friction_slip);
      return;
    }
    for (size_t c = 0; c < b->count; ++c)
      evaluate_one(p, c, b->dt, b->overlap, b->overlap_rate, b->tangential_velocity,
                   b->relative_spin, b->r_eff, b->m_eff, b->history + c * b->history_stride,
                   b->force_normal, b->force_tangential, b->torque_rolling,
                   b->work_normal_damping, b->work_tangential_damping, b->work_friction_slip);
  }

  // Contact c of the batch, whose history row is `history`.
  static void evaluate_one(const Prepared& p, size_t c, double dt, const double* overlap,
                           const double* overlap_rate, const double* tangential_velocity,
                           const double* relative_spin, const double* r_eff,
                           const double* m_eff, double* history, double* force_normal,
                           double* force_tangential, double* torque_rolling,
                           double* work_normal_damping, double* work_tangential_damping,
                           double* work_friction_slip) {
    const ContactInput in{overlap[c], overlap_rate[c], tangential_velocity[c], relative_spin[c],
                          r_eff[c],   m_eff[c],        dt};
    ContactOutput out;
    Law::force(p, in, history, out);
    force_normal[c] = out.force_normal;
    force_tangential[c] = out.force_tangential;
    torque_rolling[c] = out.torque_rolling;
    work_normal_damping[c] = out.work_normal_damping;
    work_tangential_damping[c] = out.work_tangential_damping;
    work_friction_slip[c] = out.work_friction_slip;
  }

  // The batch loop with every array restrict (the host's arrays never overlap) and the
  // history rows at a stride known here: the compiler can then turn the law's branches
  // into selects and compute several contacts at once.
  MILLSIM_SDK_VECTOR_CLONES static void
  evaluate_packed(const Prepared& p, size_t count, double dt, const double* __restrict overlap,
                  const double* __restrict overlap_rate,
                  const double* __restrict tangential_velocity,
                  const double* __restrict relative_spin, const double* __restrict r_eff,
                  const double* __restrict m_eff, double* __restrict history,
                  double* __restrict force_normal, double* __restrict force_tangential,
                  double* __restrict torque_rolling, double* __restrict work_normal_damping,
                  double* __restrict work_tangential_damping,
                  double* __restrict work_friction_slip) {
    for (size_t c = 0; c < count; ++c)
      evaluate_one(p, c, dt, overlap, overlap_rate, tangential_velocity, relative_spin, r_eff,
                   m_eff, history + c * history_count<Law>(), force_normal, force_tangential,
                   torque_rolling, work_normal_damping, work_tangential_damping,
                   work_friction_slip);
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

// The 3D batch loop of a law with force_3d, shaped like ContactLawAdapter's.
template <class Law> struct ContactLaw3dAdapter {
  using Prepared = typename Law::Prepared;
  static_assert(history_3d_kinds_valid<Law>(),
                "every history_3d entry must be MILLSIM_HISTORY_SCALAR or "
                "MILLSIM_HISTORY_TANGENT_VECTOR");
  static constexpr size_t width = history_width_3d<Law>();

  static void evaluate(const double* prepared, millsim_contact_batch_3d* b) {
    Prepared p;
    std::memcpy(&p, prepared, sizeof(Prepared));
    if (b->history_stride == width) { // rows back to back, as the host sends
      evaluate_packed(p, b->count, b->dt, b->overlap, b->overlap_rate, b->normal,
                      b->tangential_velocity, b->relative_spin, b->r_eff, b->m_eff, b->history,
                      b->force_normal, b->force_tangential, b->torque_rolling,
                      b->work_normal_damping, b->work_tangential_damping, b->work_friction_slip);
      return;
    }
    for (size_t c = 0; c < b->count; ++c)
      evaluate_one(p, c, b->dt, b->overlap, b->overlap_rate, b->normal, b->tangential_velocity,
                   b->relative_spin, b->r_eff, b->m_eff, b->history + c * b->history_stride,
                   b->force_normal, b->force_tangential, b->torque_rolling,
                   b->work_normal_damping, b->work_tangential_damping, b->work_friction_slip);
  }

  // Contact c of the batch, whose history row is `history`.
  static void
  evaluate_one(const Prepared& p, size_t c, double dt, const double* overlap,
               const double* overlap_rate, const double* normal, const double* tangential_velocity,
               const double* relative_spin, const double* r_eff, const double* m_eff,
               double* history, double* force_normal, double* force_tangential,
               double* torque_rolling, double* work_normal_damping,
               double* work_tangential_damping, double* work_friction_slip) {
    const ContactInput3d in{overlap[c],
                            overlap_rate[c],
                            Vec3::load(normal + 3 * c),
                            Vec3::load(tangential_velocity + 3 * c),
                            Vec3::load(relative_spin + 3 * c),
                            r_eff[c],
                            m_eff[c],
                            dt};
    ContactOutput3d out;
    Law::force_3d(p, in, history, out);
    force_normal[c] = out.force_normal;
    out.force_tangential.store(force_tangential + 3 * c);
    out.torque_rolling.store(torque_rolling + 3 * c);
    work_normal_damping[c] = out.work_normal_damping;
    work_tangential_damping[c] = out.work_tangential_damping;
    work_friction_slip[c] = out.work_friction_slip;
  }

  // As ContactLawAdapter::evaluate_packed: restrict arrays, rows at the declared width.
  MILLSIM_SDK_VECTOR_CLONES MILLSIM_SDK_FLATTEN static void
  evaluate_packed(const Prepared& p, size_t count, double dt, const double* __restrict overlap,
                  const double* __restrict overlap_rate, const double* __restrict normal,
                  const double* __restrict tangential_velocity,
                  const double* __restrict relative_spin, const double* __restrict r_eff,
                  const double* __restrict m_eff, double* __restrict history,
                  double* __restrict force_normal, double* __restrict force_tangential,
                  double* __restrict torque_rolling, double* __restrict work_normal_damping,
                  double* __restrict work_tangential_damping,
                  double* __restrict work_friction_slip) {
    for (size_t c = 0; c < count; ++c)
      evaluate_one(p, c, dt, overlap, overlap_rate, normal, tangential_velocity, relative_spin,
                   r_eff, m_eff, history + c * width, force_normal, force_tangential,
                   torque_rolling, work_normal_damping, work_tangential_damping,
                   work_friction_slip);
  }

  static constexpr millsim_contact_law_3d_api api{history_3d_count<Law>(), history_3d_specs<Law>(),
                                                  &evaluate};
};

// The manifest's combine_materials: the law's own, adapted, or null.
template <class Law> struct CombineMaterialsAdapter {
  static int combine(const double* a, const double* b, double* pair, char* error,
                     size_t error_size) {
    try {
      const std::string message = Law::combine_materials(a, b, pair);
      if (message.empty()) return 0;
      write_error(message, error, error_size);
      return 1;
    } catch (const std::exception& e) {
      write_error(e.what(), error, error_size);
      return 1;
    }
  }
};

template <class Law> constexpr auto combine_materials_function() {
  using Fn = decltype(millsim_plugin_manifest::combine_materials);
  if constexpr (requires { &Law::combine_materials; }) {
    return Fn{&CombineMaterialsAdapter<Law>::combine};
  } else {
    return Fn{nullptr};
  }
}

// The manifest's contact_law_3d: the adapter's api when the law has force_3d, else null.
template <class Law> constexpr const millsim_contact_law_3d_api* contact_law_3d_api() {
  if constexpr (has_force_3d<Law>()) {
    return &ContactLaw3dAdapter<Law>::api;
  } else {
    static_assert(history_3d_count<Law>() == 0, "a law with history_3d needs force_3d");
    return nullptr;
  }
}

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
constexpr millsim_plugin_manifest
make_manifest(int32_t kind, const millsim_contact_law_api* law, const millsim_geometry_api* geometry,
              const millsim_contact_law_3d_api* law_3d = nullptr,
              decltype(millsim_plugin_manifest::combine_materials) combine = nullptr) {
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
                                 geometry,
                                 sizeof(millsim_history_spec_3d),
                                 sizeof(millsim_contact_batch_3d),
                                 sizeof(millsim_contact_law_3d_api),
                                 law_3d,
                                 combine};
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
        MILLSIM_KIND_CONTACT_LAW, &::millsim::sdk::ContactLawAdapter<LAW>::api, nullptr,           \
        ::millsim::sdk::contact_law_3d_api<LAW>(),                                                 \
        ::millsim::sdk::combine_materials_function<LAW>());                                        \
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
