#include "uncertainty/joint_fit_report.hpp"

#include "io/atomic_file.hpp"
#include "io/number_text.hpp"
#include "output/summary.hpp"

#include <fmt/format.h>

#include <sstream>

namespace millsim {
namespace {

// Inserts `value` at a dotted key, making the tables on the way.
void insert_dotted(toml::table& root, const std::string& key, double value) {
  toml::table* table = &root;
  size_t start = 0;
  for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    const std::string part = key.substr(start, dot - start);
    if (!table->contains(part)) table->insert(part, toml::table{});
    table = (*table)[part].as_table();
    start = dot + 1;
  }
  table->insert_or_assign(key.substr(start), value);
}

} // namespace

void write_joint_fit(const std::filesystem::path& dir, const std::vector<FitParameter>& parameters,
                     const std::vector<MeasuredMill>& mills, const JointFit& fit, int samples) {
  toml::table params, mill_table;
  toml::array correlation, unidentified;
  std::string uncertain = "# The posterior of millsim calibrate mills as independent normals cut to "
                          "the fit's bounds (the correlation is in calibration.json)\n[uncertain]\n";
  for (size_t i = 0; i < parameters.size(); ++i) {
    params.insert(parameters[i].key,
                  toml::table{{"mean", fit.mean[i]}, {"sd", fit.sd[i]}, {"map", fit.map[i]},
                              {"bounds", toml::array{parameters[i].lo, parameters[i].hi}}});
    correlation.push_back(toml::array{});
    for (const double c : fit.correlation[i]) correlation.back().as_array()->push_back(c);
    // The prior was uniform on the bounds, so the posterior has no mass outside them.
    uncertain += fmt::format("\"{}\" = {{ normal = [{}, {}], within = [{}, {}] }}\n",
                             parameters[i].key, exact_number_text(fit.mean[i]),
                             exact_number_text(fit.sd[i]), exact_number_text(parameters[i].lo),
                             exact_number_text(parameters[i].hi));
  }
  for (size_t m = 0; m < mills.size(); ++m)
    mill_table.insert(mills[m].scene.filename().string(),
                      toml::table{{"measured_kw", mills[m].measured.kw},
                                  {"uncertainty_kw", mills[m].measured.uncertainty_kw},
                                  {"basis", mills[m].measured.basis},
                                  {"residual_kw", fit.residual[m]},
                                  {"surface_sd_kw", fit.surface_sd[m]}});
  for (const UnidentifiedDirection& u : fit.unidentified) {
    toml::array direction;
    for (const double d : u.direction) direction.push_back(d);
    unidentified.push_back(toml::table{{"direction", direction}, {"spread_ratio", u.spread_ratio}});
  }
  const toml::table json{{"parameters", params},
                         {"correlation", correlation},
                         {"mills", mill_table},
                         {"unidentified", unidentified},
                         {"samples_per_mill", samples},
                         {"method", "quadratic response surface per mill, posterior on a zoomed "
                                    "grid with a uniform prior on the bounds"}};
  write_file_atomically(dir / "calibration.json", summary_json(json));
  write_file_atomically(dir / "calibrated.toml",
                        calibrated_toml_text(parameters, fit,
                                             "# Posterior means of millsim calibrate mills (sd and "
                                             "correlation in calibration.json)\n"));
  write_file_atomically(dir / "uncertain.toml", uncertain);
}

std::string calibrated_toml_text(const std::vector<FitParameter>& parameters, const JointFit& fit,
                                 const std::string& header) {
  toml::table calibrated;
  for (size_t i = 0; i < parameters.size(); ++i)
    insert_dotted(calibrated, parameters[i].key, fit.mean[i]);
  std::ostringstream text;
  text << header << calibrated << "\n";
  return text.str();
}

std::string joint_fit_text(const std::vector<FitParameter>& parameters,
                           const std::vector<MeasuredMill>& mills, const JointFit& fit) {
  std::string out;
  for (size_t i = 0; i < parameters.size(); ++i)
    out += fmt::format("  {:<28} {:.4g} +- {:.2g} (posterior mean +- sd; mode {:.4g}; bounds "
                       "[{:g}, {:g}])\n",
                       parameters[i].key, fit.mean[i], fit.sd[i], fit.map[i], parameters[i].lo,
                       parameters[i].hi);
  for (size_t i = 0; i < parameters.size(); ++i)
    for (size_t j = i + 1; j < parameters.size(); ++j)
      out += fmt::format("  correlation {} / {}: {:.2f}\n", parameters[i].key, parameters[j].key,
                         fit.correlation[i][j]);
  for (size_t m = 0; m < mills.size(); ++m)
    out += fmt::format("  {:<28} measured {:.4f} kW {}, residual {:+.4f} kW (surface sd {:.4f})\n",
                       mills[m].scene.filename().string(), mills[m].measured.kw,
                       mills[m].measured.basis, fit.residual[m],
                       fit.surface_sd[m]);
  for (const UnidentifiedDirection& u : fit.unidentified) {
    std::string direction;
    for (size_t i = 0; i < parameters.size(); ++i)
      direction += fmt::format("{}{:+.2f} {}", i ? ", " : "", u.direction[i], parameters[i].key);
    out += fmt::format("  NOT IDENTIFIED along ({}) in the box scaled to [0, 1]: the posterior "
                       "spreads {:.0f} % as far as the prior there; the measurements cannot pin "
                       "this combination down\n",
                       direction, 100 * u.spread_ratio);
  }
  return out;
}

} // namespace millsim
