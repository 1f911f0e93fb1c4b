// Side-by-side benchmark, millsim half: settles the standard scene (or a scene file) with the
// mill standing, writes the same state as a LIGGGHTS input (data file with the balls, STL of
// the liner extruded thin, input script with the same Hooke contacts, speed and time step),
// then times millsim for the same number of steps from that state, standing and turning.
// bench/liggghts_side_by_side.sh runs LIGGGHTS on the files and prints the ratios.
//
// Usage: millsim_liggghts_input OUT_DIR STEPS [ARC_PIECES] [scene.toml]
// Prints "millsim_us_per_step_standing X" and "millsim_us_per_step_turning X" and the total
// ball mass LIGGGHTS must report.
#include "core/engine.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/core.h>
#include <fmt/os.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace {

struct Point {
  double x, y;
};

// The outline as a polygon: segments as they are, arcs cut into `pieces` equal chords.
std::vector<Point> polygon_of(const std::vector<millsim_primitive>& outline, int pieces) {
  std::vector<Point> out;
  for (const auto& p : outline) {
    if (p.type == MILLSIM_SEGMENT) {
      out.push_back({p.x0, p.y0});
      continue;
    }
    const double a0 = std::atan2(p.y0 - p.cy, p.x0 - p.cx);
    const double a1 = std::atan2(p.y1 - p.cy, p.x1 - p.cx);
    double sweep = p.type == MILLSIM_ARC ? a1 - a0 : a0 - a1;
    while (sweep <= 0.0)
      sweep += 2.0 * std::numbers::pi;
    const double sign = p.type == MILLSIM_ARC ? 1.0 : -1.0;
    const double rho = std::hypot(p.x0 - p.cx, p.y0 - p.cy);
    for (int k = 0; k < pieces; ++k) {
      const double a = a0 + sign * sweep * k / pieces;
      out.push_back({p.cx + rho * std::cos(a), p.cy + rho * std::sin(a)});
    }
  }
  return out;
}

// Each polygon edge becomes a rectangle of two triangles from z = -h to z = +h.
int write_stl(const std::filesystem::path& file, const std::vector<Point>& poly, double h) {
  auto out = fmt::output_file(file.string());
  out.print("solid shell\n");
  int triangles = 0;
  auto facet = [&](Point a, double za, Point b, double zb, Point c, double zc) {
    out.print("facet normal 0 0 0\nouter loop\n");
    out.print("vertex {:.9e} {:.9e} {:.9e}\n", a.x, a.y, za);
    out.print("vertex {:.9e} {:.9e} {:.9e}\n", b.x, b.y, zb);
    out.print("vertex {:.9e} {:.9e} {:.9e}\n", c.x, c.y, zc);
    out.print("endloop\nendfacet\n");
    ++triangles;
  };
  for (size_t k = 0; k < poly.size(); ++k) {
    const Point a = poly[k];
    const Point b = poly[(k + 1) % poly.size()];
    facet(a, -h, b, -h, b, h);
    facet(a, -h, b, h, a, h);
  }
  out.print("endsolid shell\n");
  return triangles;
}

// Wall time per step, as LIGGGHTS's loop time [s].
double seconds_per_step(millsim::Engine& engine, long steps) {
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k)
    engine.step();
  const std::chrono::duration<double> d = std::chrono::steady_clock::now() - start;
  return d.count() / static_cast<double>(steps);
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    fmt::print(stderr, "usage: {} OUT_DIR STEPS [ARC_PIECES] [scene.toml]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const long steps = std::stol(argv[2]);
  const int pieces = argc > 3 ? std::stoi(argv[3]) : 30;
  const std::optional<std::string> scene_file =
      argc > 4 ? std::optional<std::string>(argv[4]) : std::nullopt;
  std::filesystem::create_directories(dir);

  const auto doc = scene_file ? millsim::parse_scene_file(*scene_file)
                              : millsim::parse_scene_text(millsim::standard_scene_text(), "standard");
  const auto scene = millsim::resolve_scene(doc, scene_file.value_or("standard"), ".");
  if (scene.contact.plugin->name() != "linear_spring_dashpot" ||
      scene.ball_liner_contact.values != scene.contact.values) {
    fmt::print(stderr, "the side-by-side benchmark needs one linear_spring_dashpot law\n");
    return 2;
  }
  auto model = millsim::build_mill(scene);
  millsim::Engine settled(model.setup);
  for (long k = 0; k < static_cast<long>(std::llround(scene.settle_time / scene.time_step)); ++k)
    settled.step();

  // Ball types by radius (the size classes); type count + 1 is the liner.
  const millsim::Balls& b = settled.balls();
  std::map<double, int> type_of_radius;
  for (Eigen::Index i = 0; i < b.size(); ++i)
    type_of_radius.emplace(b.radius[i], 0);
  int types = 0;
  std::map<int, double> mass_of_type;
  for (auto& [r, t] : type_of_radius)
    t = ++types;
  const int wall_type = types + 1;
  const double density = scene.charge.density;
  const double outer = settled.liner()->outer_radius();
  const double h = 0.05 * outer; // half thickness of the extruded shell [m]

  {
    auto data = fmt::output_file((dir / "balls.data").string());
    data.print("millsim standard scene after settling\n\n{} atoms\n{} atom types\n\n",
               b.size(), wall_type);
    data.print("{:.9e} {:.9e} xlo xhi\n{:.9e} {:.9e} ylo yhi\n{:.9e} {:.9e} zlo zhi\n\nAtoms\n\n",
               -1.1 * outer, 1.1 * outer, -1.1 * outer, 1.1 * outer, -2.0 * h, 2.0 * h);
    for (Eigen::Index i = 0; i < b.size(); ++i) {
      const int t = type_of_radius[b.radius[i]];
      mass_of_type[t] = b.mass[i];
      // atom_style granular: id type diameter density x y z. In 2D LIGGGHTS takes the
      // density per area (mass = pi r^2 density), so the sphere's mass needs 4 r / 3 of it.
      data.print("{} {} {:.9e} {:.9e} {:.9e} {:.9e} 0\n", i + 1, t, 2.0 * b.radius[i],
                 density * 4.0 * b.radius[i] / 3.0, b.x[i], b.y[i]);
    }
    data.print("\nVelocities\n\n");
    for (Eigen::Index i = 0; i < b.size(); ++i)
      data.print("{} {:.9e} {:.9e} 0 0 0 {:.9e}\n", i + 1, b.vx[i], b.vy[i], b.omega[i]);
  }
  const int triangles =
      write_stl(dir / "shell.stl", polygon_of(settled.liner()->primitives(), pieces), h);

  // Linear law constants: k_n, k_t, restitution, friction (rolling resistance must be off).
  const auto& v = scene.contact.values;
  const double log_e = std::log(v[2]);
  const double zeta = -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
  auto matrix = [&](const char* name, auto value) {
    std::string line = fmt::format("fix m_{} all property/global {} peratomtypepair {}", name,
                                   name, wall_type);
    for (int i = 1; i <= wall_type; ++i)
      for (int j = 1; j <= wall_type; ++j)
        line.append(fmt::format(" {:.9e}", value(i, j)));
    return line;
  };
  // Effective mass of a type pair; the liner is infinitely heavy.
  auto m_eff = [&](int i, int j) {
    if (i == wall_type) return mass_of_type[j];
    if (j == wall_type) return mass_of_type[i];
    return mass_of_type[i] * mass_of_type[j] / (mass_of_type[i] + mass_of_type[j]);
  };
  const double period = 2.0 * std::numbers::pi / model.schedule.mill_omega;
  {
    auto in = fmt::output_file((dir / "in.mill").string());
    in.print("# generated by millsim_liggghts_input from the millsim scene '{}'\n", scene.source);
    in.print("atom_style granular\natom_modify map array\ndimension 2\nboundary f f p\n"
             "newton off\ncommunicate single vel yes\nunits si\n");
    in.print("read_data balls.data\n");
    // Skin as millsim's: 0.2 of the smallest radius.
    in.print("neighbor {:.9e} bin\nneigh_modify delay 0\n", 0.2 * b.radius.minCoeff());
    in.print("{}\n", matrix("kn", [&](int, int) { return v[0]; }));
    in.print("{}\n", matrix("kt", [&](int, int) { return v[1]; }));
    in.print("{}\n", matrix("gamman_abs", [&](int i, int j) {
               return 2.0 * zeta * std::sqrt(v[0] * m_eff(i, j));
             }));
    in.print("{}\n", matrix("gammat_abs", [&](int i, int j) {
               return 2.0 * zeta * std::sqrt(v[1] * m_eff(i, j));
             }));
    in.print("{}\n", matrix("coefficientFriction", [&](int, int) { return v[3]; }));
    in.print("pair_style gran model hooke/stiffness tangential history absolute_damping on\n"
             "pair_coeff * *\n");
    in.print("timestep {:.9e}\n", scene.time_step);
    in.print("fix gravi all gravity 9.81 vector 0.0 -1.0 0.0\n");
    in.print("fix cad all mesh/surface file shell.stl type {}\n", wall_type);
    in.print("fix walls all wall/gran model hooke/stiffness tangential history "
             "mesh n_meshes 1 meshes cad absolute_damping on\n");
    in.print("variable turning index 1\n");
    in.print("if \"${{turning}} == 1\" then \"fix spin all move/mesh mesh cad rotate origin 0 0 0 "
             "axis 0 0 1 period {:.9e}\"\n",
             period);
    in.print("fix integr all nve/sphere\nfix e2d all enforce2d\n");
    in.print("variable total_mass equal mass(all)\n");
    in.print("print \"total_mass ${{total_mass}}\"\n");
    in.print("thermo {}\nrun {}\n", steps, steps);
  }
  fmt::print("balls {}\ntriangles {}\nexpected_total_mass {:.9e}\n", b.size(), triangles,
             b.mass.sum());

  millsim::Engine standing = settled;
  fmt::print("millsim_us_per_step_standing {:.4f}\n", 1e6 * seconds_per_step(standing, steps));
  millsim::Engine turning = settled;
  turning.set_mill_speed(model.schedule.mill_omega);
  fmt::print("millsim_us_per_step_turning {:.4f}\n", 1e6 * seconds_per_step(turning, steps));
  return 0;
}
