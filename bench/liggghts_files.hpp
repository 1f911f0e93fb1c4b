// What the side-by-side benchmarks against LIGGGHTS write for it, shared by the 2D slice
// (liggghts_input.cpp) and the 3D slab (liggghts_input_3d.cpp): the liner as an extruded
// STL, the Hooke contacts with millsim's linear law constants, and millsim's own time per
// step.
#pragma once

#include <millsim/plugin_api.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace millsim_bench {

// The generators' command line: OUT_DIR STEPS [ARC_PIECES] [scene.toml]; the output
// directory is made. Prints the usage and exits 2 when it is short.
struct GeneratorArgs {
  std::filesystem::path dir;
  long steps;
  int pieces;                     // chords per arc of the STL (default 30)
  std::optional<std::string> scene_file;
};
GeneratorArgs generator_args(int argc, char** argv);

// Types 1, 2, ... of the balls by radius (the size classes), ascending.
std::map<double, int> types_by_radius(const double* radius, long count);

struct Point {
  double x, y;
};

// The outline as a polygon: segments as they are, arcs cut into `pieces` equal chords.
std::vector<Point> polygon_of(const std::vector<millsim_primitive>& outline, int pieces);

// Each polygon edge becomes a rectangle of two triangles from z0 to z1; returns the number
// of triangles.
int write_stl(const std::filesystem::path& file, const std::vector<Point>& poly, double z0,
              double z1);

// The LIGGGHTS lines of millsim's linear_spring_dashpot law: per type pair the stiffnesses,
// the absolute damping 2 zeta sqrt(k m_eff) of the restitution, the friction, then the pair
// style. `law` holds normal_stiffness, shear_stiffness, restitution, friction (in that
// order); types 1 .. wall_type - 1 are balls of the masses given, wall_type is the liner
// (infinitely heavy).
std::string hooke_contact_lines(const std::vector<double>& law,
                                const std::map<int, double>& mass_of_type, int wall_type);

// Wall time per step of `steps` steps, as LIGGGHTS's loop time [s].
template <class Engine> double seconds_per_step(Engine& engine, long steps) {
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k)
    engine.step();
  const std::chrono::duration<double> d = std::chrono::steady_clock::now() - start;
  return d.count() / static_cast<double>(steps);
}

} // namespace millsim_bench
