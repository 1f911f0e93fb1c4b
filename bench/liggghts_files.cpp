#include "liggghts_files.hpp"

#include <fmt/core.h>
#include <fmt/os.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

namespace millsim_bench {

GeneratorArgs generator_args(int argc, char** argv) {
  if (argc < 3) {
    fmt::print(stderr, "usage: {} OUT_DIR STEPS [ARC_PIECES] [scene.toml]\n", argv[0]);
    std::exit(2);
  }
  GeneratorArgs a{argv[1], std::stol(argv[2]), argc > 3 ? std::stoi(argv[3]) : 30,
                  argc > 4 ? std::optional<std::string>(argv[4]) : std::nullopt};
  std::filesystem::create_directories(a.dir);
  return a;
}

std::map<double, int> types_by_radius(const double* radius, long count) {
  std::map<double, int> types;
  for (long i = 0; i < count; ++i)
    types.emplace(radius[i], 0);
  int type = 0;
  for (auto& [r, t] : types)
    t = ++type;
  return types;
}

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

int write_stl(const std::filesystem::path& file, const std::vector<Point>& poly, double z0,
              double z1) {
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
    facet(a, z0, b, z0, b, z1);
    facet(a, z0, b, z1, a, z1);
  }
  out.print("endsolid shell\n");
  return triangles;
}

std::string hooke_contact_lines(const std::vector<double>& law,
                                const std::map<int, double>& mass_of_type, int wall_type) {
  const double log_e = std::log(law[2]);
  const double zeta = -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
  auto m_eff = [&](int i, int j) {
    if (i == wall_type && j == wall_type) return 0.0; // the liner never touches itself
    if (i == wall_type) return mass_of_type.at(j);
    if (j == wall_type) return mass_of_type.at(i);
    return mass_of_type.at(i) * mass_of_type.at(j) / (mass_of_type.at(i) + mass_of_type.at(j));
  };
  auto matrix = [&](const char* name, auto value) {
    std::string line = fmt::format("fix m_{} all property/global {} peratomtypepair {}", name,
                                   name, wall_type);
    for (int i = 1; i <= wall_type; ++i)
      for (int j = 1; j <= wall_type; ++j)
        line.append(fmt::format(" {:.9e}", value(i, j)));
    return line.append("\n");
  };
  std::string lines;
  lines += matrix("kn", [&](int, int) { return law[0]; });
  lines += matrix("kt", [&](int, int) { return law[1]; });
  lines += matrix("gamman_abs",
                  [&](int i, int j) { return 2.0 * zeta * std::sqrt(law[0] * m_eff(i, j)); });
  lines += matrix("gammat_abs",
                  [&](int i, int j) { return 2.0 * zeta * std::sqrt(law[1] * m_eff(i, j)); });
  lines += matrix("coefficientFriction", [&](int, int) { return law[3]; });
  lines += "pair_style gran model hooke/stiffness tangential history absolute_damping on\n"
           "pair_coeff * *\n";
  return lines;
}

} // namespace millsim_bench
