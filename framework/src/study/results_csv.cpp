#include "study/results_csv.hpp"

#include "formulas/gross_power.hpp"
#include "formulas/scene_formulas.hpp"
#include "io/number_text.hpp"

#include <fmt/format.h>

#include <algorithm>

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

bool has_gross_columns(const std::vector<StudyCase>& cases) {
  return std::any_of(cases.begin(), cases.end(),
                     [](const StudyCase& c) { return gross_power(c.scene, 0.0).has_value(); });
}

std::string results_header(const StudySpec& study, bool gross_columns) {
  std::string out = "case,id";
  for (const StudyAxis& axis : study.axes)
    out.append(",").append(csv_field(axis.key));
  out += ",seed,status,power_kw,power_kw_ci95,power_torque_kw,estimate_gap,balls,bond_kw,"
         "torque_arm_kw";
  if (gross_columns) out += ",gross_kw,gross_kw_ci95";
  return out + ",wall_s\n";
}

std::string results_row(const StudyCase& c, const CaseOutcome& o, bool gross_columns) {
  std::string out = fmt::format("{},{}", c.number, c.id);
  for (const std::string& v : c.axis_values)
    out.append(",").append(csv_field(v));
  const EmpiricalPower e = empirical_power(c.scene);
  const auto number = [&](double x) { return o.ok ? exact_number_text(x) : std::string(); };
  out += fmt::format(",{},{},{},{},{},{},{},{},{}", c.seed, o.ok ? "ok" : "unstable",
                     number(o.power_kw), number(o.power_kw_ci95), number(o.power_torque_kw),
                     number(o.estimate_gap), o.balls, exact_number_text(e.bond_w / 1000.0),
                     exact_number_text(e.torque_arm_w / 1000.0));
  if (gross_columns) out += gross_fields(c, o);
  return out + fmt::format(",{}\n", exact_number_text(o.wall_s));
}

std::string gross_fields(const StudyCase& c, const CaseOutcome& o) {
  const auto g = gross_power(c.scene, o.power_kw);
  if (!g || !o.ok) return ",,";
  return fmt::format(",{},{}", exact_number_text(g->gross_kw),
                     exact_number_text(gross_interval_kw(*g, o.power_kw_ci95)));
}

} // namespace millsim
