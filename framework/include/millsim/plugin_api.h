/* millsim plugin ABI, version 1.3.
 *
 * A plugin is a shared library that exports one C function,
 *     const millsim_plugin_manifest* millsim_get_manifest(void);
 * returning a manifest that lives as long as the library is loaded. The host checks the
 * ABI version and the struct sizes in the manifest before it touches anything else, so a
 * plugin built against another version of this header is refused with a message instead
 * of crashing. Only plain C data crosses the boundary (pointers, counts, doubles).
 *
 * Versioning: a change of MILLSIM_ABI_MAJOR breaks plugins; a minor version only appends
 * members at the end of structs (whose sizes the host checks) or flags, and never changes
 * meaning. 1.1 added MILLSIM_PARAM_RESTITUTION; 1.2 added contacts in three dimensions
 * (millsim_contact_law_3d_api, appended to the manifest); 1.3 added materials (the
 * MILLSIM_PARAM_MATERIAL flags and combine_materials, appended to the manifest). The host
 * still loads 1.0 and 1.1 plugins, for 2D scenes, and 1.2 plugins, without materials.
 *
 * Units are SI everywhere. Conventions for a contact between body i and body j (j may be
 * the liner): n is the unit normal pointing from j to i, t = z x n its tangent in the
 * plane, the force on i is F_n n + F_t t and j receives the opposite.
 *
 * Most authors do not write against this header directly: millsim/sdk.hpp turns a small
 * struct with an inline force() into a complete plugin.
 */
#ifndef MILLSIM_PLUGIN_API_H
#define MILLSIM_PLUGIN_API_H

#include <stddef.h>
#include <stdint.h>

#define MILLSIM_ABI_MAJOR 1
#define MILLSIM_ABI_MINOR 3
#define MILLSIM_MANIFEST_SYMBOL "millsim_get_manifest"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum millsim_plugin_kind {
  MILLSIM_KIND_CONTACT_LAW = 1,
  MILLSIM_KIND_GEOMETRY = 2
} millsim_plugin_kind;

typedef enum millsim_param_flags {
  MILLSIM_PARAM_REQUIRED = 1,      /* no default: the scene must give a value */
  MILLSIM_PARAM_MIN_EXCLUSIVE = 2, /* value > min_value instead of >= */
  MILLSIM_PARAM_MAX_EXCLUSIVE = 4, /* value < max_value instead of <= */
  MILLSIM_PARAM_INTEGER = 8,       /* value must be a whole number */
  /* ABI 1.1: the restitution of a normal impact that the user asks for (at most one
   * parameter of a contact law). At start-up the host integrates a single normal impact with
   * the law's own evaluate() and adjusts the value it passes to prepare() until the realised
   * restitution equals the requested one; the law derives its damping from that value as
   * usual. The host ignores the flag in plugins built for ABI 1.0. */
  MILLSIM_PARAM_RESTITUTION = 16,
  /* ABI 1.3: a property of one body's material (a modulus, a stiffness), which a scene's
   * [materials.NAME] may give. For a pair of bodies of materials a and b the host hands
   * prepare() the pair's value: the law's combine_materials() when it has one, else the
   * rule below (the arithmetic mean (a + b) / 2 unless a COMBINE flag names another); a
   * material that meets itself, or an identical one, gives its own value in either case.
   * Parameters without the flag belong to the pair (restitution, friction): [contact] or a
   * [material_pairs.A.B] table gives them. The host ignores these flags in plugins built
   * for ABI 1.0 to 1.2. */
  MILLSIM_PARAM_MATERIAL = 32,
  MILLSIM_PARAM_COMBINE_HARMONIC = 64,  /* 2 a b / (a + b): two springs in series, each of
                                           twice its material's stiffness */
  MILLSIM_PARAM_COMBINE_GEOMETRIC = 128 /* sqrt(a b) */
} millsim_param_flags;

/* One scene key a plugin reads, e.g. `normal_stiffness` under [contact]. */
typedef struct millsim_param_spec {
  const char* name;     /* TOML key */
  const char* unit;     /* SI unit, "1" when dimensionless */
  const char* doc;      /* one line */
  double default_value; /* ignored when MILLSIM_PARAM_REQUIRED */
  double min_value;     /* bounds, -HUGE_VAL / HUGE_VAL when open */
  double max_value;
  uint32_t flags; /* millsim_param_flags */
} millsim_param_spec;

/* One double of per-contact memory, zero when a contact is born. */
typedef struct millsim_history_spec {
  const char* name;
  const char* unit;
  int32_t parity; /* +1: unchanged when i and j swap, -1: changes sign */
} millsim_history_spec;

/* A batch of contacts of one law and one material pair, structure of arrays. Every input
 * and output array holds `count` entries, and no two arrays overlap. The law must write
 * every output entry. */
typedef struct millsim_contact_batch {
  size_t count;
  double dt; /* time step [s] */

  const double* overlap;      /* delta_n > 0 [m] */
  const double* overlap_rate; /* d(delta_n)/dt, > 0 while approaching [m/s] */
  const double*
      tangential_velocity;     /* velocity of i's contact point relative to j's, along t [m/s] */
  const double* relative_spin; /* omega_i - omega_j (liner: omega_i - omega_mill) [rad/s] */
  const double* r_eff;         /* r_i r_j / (r_i + r_j); liner: r_i [m] */
  const double* m_eff;         /* m_i m_j / (m_i + m_j); liner: m_i [kg] */
  double* history;             /* count rows of history_stride doubles, in/out */
  size_t history_stride;

  double* force_normal;            /* F_n on i, > 0 repulsive [N] */
  double* force_tangential;        /* F_t on i along t [N] */
  double* torque_rolling;          /* extra torque on i about z, j gets the opposite [N m] */
  double* work_normal_damping;     /* energy dissipated in this step, >= 0 [J] */
  double* work_tangential_damping; /* [J] */
  double* work_friction_slip;      /* [J] */
} millsim_contact_batch;

typedef struct millsim_contact_law_api {
  size_t n_params;
  const millsim_param_spec* params;
  size_t n_history;
  const millsim_history_spec* history;
  size_t prepared_size; /* doubles of derived constants per material pair */

  /* Derives the constants of one material pair from its parameter values (in `params`
   * order, validated against the specs by the host). Returns 0, or non-zero after writing
   * a message to `error`. Called once per pair at start-up. */
  int (*prepare)(const double* values, double* prepared, char* error, size_t error_size);

  /* Computes forces and dissipated work for a whole batch. Must not throw. */
  void (*evaluate)(const double* prepared, millsim_contact_batch* batch);

  /* For a head-on impact at `impact_velocity` [m/s]: the contact duration [s] and the
   * largest stable explicit time step [s]. m_eff_tangential [kg] is the effective mass of
   * the tangential (sliding and rolling) mode, which rotation makes lighter. */
  void (*time_scales)(const double* prepared, double m_eff, double m_eff_tangential, double r_eff,
                      double impact_velocity, double* contact_time, double* critical_time_step);
} millsim_contact_law_api;

/* ABI 1.2: one double, or three, of a 3D contact's memory, zero when a contact is born. */
typedef enum millsim_history_kind {
  MILLSIM_HISTORY_SCALAR = 0, /* one double, left as the law wrote it */
  /* three doubles (x, y, z), a vector in the contact plane (a tangential spring, say). Before
   * every evaluate the host turns it into the current contact plane: it removes its
   * component along the current normal and restores its length, so that a contact plane
   * that rotates (a ball rolling round another, or round the turning shell) neither leaks
   * the vector into the normal direction nor changes the energy it stores. */
  MILLSIM_HISTORY_TANGENT_VECTOR = 1
} millsim_history_kind;

typedef struct millsim_history_spec_3d {
  const char* name;
  const char* unit;
  int32_t parity; /* +1: unchanged when i and j swap, -1: changes sign */
  int32_t kind;   /* millsim_history_kind */
} millsim_history_spec_3d;

/* ABI 1.2: a batch of 3D contacts of one law and one material pair. Scalars as in
 * millsim_contact_batch; a vector is three doubles (x, y, z) per contact, back to back
 * (entry c at [3c, 3c + 3)). n is the unit normal from j to i; the force on i is
 * F_n n + F_t with F_t in the contact plane, and j receives the opposite. The host keeps the
 * contact point at the middle of the overlap. */
typedef struct millsim_contact_batch_3d {
  size_t count;
  double dt; /* time step [s] */

  const double* overlap;      /* delta_n > 0 [m] */
  const double* overlap_rate; /* d(delta_n)/dt, > 0 while approaching [m/s] */
  const double* normal;       /* vector: n, unit [1] */
  const double* tangential_velocity; /* vector: velocity of i's contact point relative to j's,
                                        in the contact plane [m/s] */
  const double* relative_spin; /* vector: omega_i - omega_j (liner, end wall: omega_i - the
                                  mill's angular velocity) [rad/s] */
  const double* r_eff;         /* r_i r_j / (r_i + r_j); liner, end wall: r_i [m] */
  const double* m_eff;         /* m_i m_j / (m_i + m_j); liner, end wall: m_i [kg] */
  double* history;             /* count rows of history_stride doubles, in/out */
  size_t history_stride;

  double* force_normal;     /* F_n on i, > 0 repulsive [N] */
  double* force_tangential; /* vector: F_t on i, in the contact plane [N] */
  double* torque_rolling;   /* vector: extra torque on i (rolling and twisting resistance);
                               j gets the opposite [N m] */
  double* work_normal_damping;     /* energy dissipated in this step, >= 0 [J] */
  double* work_tangential_damping; /* [J] */
  double* work_friction_slip;      /* [J] */
} millsim_contact_batch_3d;

/* ABI 1.2: what a contact law adds to run 3D scenes. It shares the parameters, prepare() and
 * time_scales() of its millsim_contact_law_api (the same prepared constants reach both
 * evaluates); only the history layout and the batch differ. */
typedef struct millsim_contact_law_3d_api {
  size_t n_history; /* entries of `history`; a row is as wide as their doubles together */
  const millsim_history_spec_3d* history;
  /* Computes forces and dissipated work for a whole 3D batch. Must not throw. */
  void (*evaluate)(const double* prepared, millsim_contact_batch_3d* batch);
} millsim_contact_law_3d_api;

typedef enum millsim_primitive_type {
  MILLSIM_SEGMENT = 1, /* straight line from (x0,y0) to (x1,y1) */
  MILLSIM_ARC = 2,     /* arc about (cx,cy), counter-clockwise from (x0,y0) to (x1,y1):
                          concave seen from the charge, like the shell */
  MILLSIM_ARC_CW = 3   /* arc about (cx,cy), clockwise from (x0,y0) to (x1,y1): convex seen
                          from the charge, like a semicircular lifter */
} millsim_primitive_type;

typedef enum millsim_surface {
  MILLSIM_SURFACE_SHELL = 1, /* the mill shell between lifters */
  MILLSIM_SURFACE_LIFTER = 2
} millsim_surface;

/* One piece of the liner's cross-section in the mill frame (mill axis at the origin). */
typedef struct millsim_primitive {
  int32_t type;    /* millsim_primitive_type */
  int32_t surface; /* millsim_surface */
  double x0, y0;   /* start point [m] */
  double x1, y1;   /* end point [m] */
  double cx, cy;   /* arc centre [m]; unused for segments */
} millsim_primitive;

typedef struct millsim_geometry_api {
  size_t n_params;
  const millsim_param_spec* params;

  /* Writes the liner outline for a shell of radius `shell_radius` [m]: one closed chain of
   * primitives, each starting where the previous one ends, going counter-clockwise round
   * the axis, with the charge on the axis side. Writes at most `capacity` primitives and
   * returns how many the outline has (call with capacity 0 to size the buffer), or a
   * negative number after writing a message to `error`. */
  int64_t (*build)(const double* values, double shell_radius, millsim_primitive* out,
                   size_t capacity, char* error, size_t error_size);
} millsim_geometry_api;

typedef struct millsim_plugin_manifest {
  uint32_t abi_major; /* MILLSIM_ABI_MAJOR the plugin was built with */
  uint32_t abi_minor;
  /* sizeof of each ABI struct as the plugin saw it */
  uint32_t manifest_size;
  uint32_t param_spec_size;
  uint32_t history_spec_size;
  uint32_t contact_batch_size;
  uint32_t contact_law_api_size;
  uint32_t primitive_size;
  uint32_t geometry_api_size;
  const char* toolchain; /* compiler that built the plugin, for messages */

  int32_t kind;          /* millsim_plugin_kind */
  const char* name;      /* equals the library's file stem and the scene's value */
  const char* version;   /* of the plugin itself */
  const char* summary;   /* one line */
  const char* reference; /* where its equations come from */
  const millsim_contact_law_api* contact_law; /* when kind is MILLSIM_KIND_CONTACT_LAW */
  const millsim_geometry_api* geometry;       /* when kind is MILLSIM_KIND_GEOMETRY */

  /* ABI 1.2 (absent from the manifests of 1.0 and 1.1 plugins, which the host reads by their
   * smaller manifest_size): */
  uint32_t history_spec_3d_size;
  uint32_t contact_batch_3d_size;
  uint32_t contact_law_3d_api_size;
  /* null: the law runs 2D scenes only, and a 3D scene that names it is refused */
  const millsim_contact_law_3d_api* contact_law_3d;

  /* ABI 1.3 (absent from older manifests, which the host reads by their smaller size): null,
   * or how the values of two materials combine into a pair's, for laws whose pair values
   * couple parameters (Hertz: E* and G* from E and nu of both). `material_a`, `material_b`
   * and `pair` hold the law's n_params values in declared order; a and b agree on every
   * parameter without MILLSIM_PARAM_MATERIAL, and the law writes all of `pair`. Returns 0,
   * or non-zero after writing a message to `error`. Not called when a and b are equal. */
  int (*combine_materials)(const double* material_a, const double* material_b, double* pair,
                           char* error, size_t error_size);
} millsim_plugin_manifest;

typedef const millsim_plugin_manifest* (*millsim_manifest_fn)(void);

#ifdef __cplusplus
}
#endif

#endif
