#include "study/results_csv.hpp"

#include "formulas/scene_formulas.hpp"
#include "io/number_text.hpp"

#include <fmt/format.h>

namespace millsim {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

std::string results_header(const StudySpec& study) {
  std::string out = "case,id";
  for (const StudyAxis& axis : study.axes)
    out.append(",").append(csv_field(axis.key));
  return out + ",seed,status,power_kw,power_kw_ci95,power_torque_kw,estimate_gap,balls,"
               "bond_kw,torque_arm_kw,wall_s\n";
}

std::string results_row(const StudyCase& c, const CaseOutcome& o) {
  std::string out = fmt::format("{},{}", c.number, c.id);
  for (const std::string& v : c.axis_values)
    out.append(",").append(csv_field(v));
  const EmpiricalPower e = empirical_power(c.scene);
  const auto number = [&](double x) { return o.ok ? exact_number_text(x) : std::string(); };
  out += fmt::format(",{},{},{},{},{},{},{},{},{},{}\n", c.seed, o.ok ? "ok" : "unstable",
                     number(o.power_kw), number(o.power_kw_ci95), number(o.power_torque_kw),
                     number(o.estimate_gap), o.balls, exact_number_text(e.bond_w / 1000.0),
                     exact_number_text(e.torque_arm_w / 1000.0), exact_number_text(o.wall_s));
  return out;
}

} // namespace millsim
