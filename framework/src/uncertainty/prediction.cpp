#include "uncertainty/prediction.hpp"

#include "formulas/gross_power.hpp"
#include "formulas/scene_formulas.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"
#include "output/summary.hpp"
#include "draw/line_plot.hpp"
#include "study/results_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace millsim {
namespace {

// The sample quantile at Weibull's plotting position: rank q (N + 1), interpolated between
// order statistics and held at the extremes (Hyndman & Fan's type 6). Of N samples and one
// more from the same distribution, the new one falls below the k-th smallest with probability
// k / (N + 1), so [quantile(a), quantile(1 - a)] covers a new draw with probability 1 - 2a
// (less where the ranks are clamped: N < 1 / a - 1).
double quantile(const std::vector<double>& sorted, double q) {
  const double n = static_cast<double>(sorted.size());
  const double rank = std::clamp(q * (n + 1.0), 1.0, n); // 1-based
  const auto below = static_cast<size_t>(std::floor(rank)) - 1;
  const size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (rank - std::floor(rank)) * (sorted[above] - sorted[below]);
}

toml::array band_array(const QuantileBand& b) { return toml::array{b.low, b.high}; }

toml::table distribution_table(const UncertainInput& input) {
  switch (input.kind) {
  case DistributionKind::uniform:
    return toml::table{{"uniform", toml::array{input.first, input.second}}};
  case DistributionKind::normal:
    return toml::table{{"normal", toml::array{input.first, input.second}},
                       {"truncated_to_central", 1.0 - normal_truncation}};
  case DistributionKind::choice: {
    toml::array choices;
    for (const std::string& c : input.choices) choices.push_back(c);
    return toml::table{{"choice", choices}};
  }
  }
  return {};
}

void write_histogram(const std::filesystem::path& file, const Prediction& p) {
  const auto& values = p.power_kw_per_sample;
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double lo = *lo_it, width = std::max(*hi_it - lo, 1e-9 * std::abs(lo) + 1e-12);
  const int bins = std::max(4, static_cast<int>(std::ceil(std::sqrt(values.size()))));
  std::vector<int> counts(bins, 0);
  for (const double v : values)
    ++counts[std::min(bins - 1, static_cast<int>((v - lo) / width * bins))];
  PlotSeries histogram;
  histogram.name = "samples per bin";
  histogram.markers = false;
  histogram.rgb = {0.2, 0.3, 0.7};
  histogram.x.push_back(lo);
  histogram.y.push_back(0.0);
  for (int b = 0; b < bins; ++b)
    for (const int edge : {b, b + 1}) {
      histogram.x.push_back(lo + width * edge / bins);
      histogram.y.push_back(counts[b]);
    }
  histogram.x.push_back(lo + width);
  histogram.y.push_back(0.0);
  // Headroom above the tallest bin for the legend.
  const double top = *std::max_element(counts.begin(), counts.end()) * 1.4;
  const auto band_lines = [&](std::string name, std::vector<double> x, std::vector<double> y,
                              bool dashed) {
    PlotSeries line;
    line.name = std::move(name);
    line.x = std::move(x);
    line.y = std::move(y);
    line.markers = false;
    line.dashed = dashed;
    line.rgb = {0.8, 0.1, 0.1};
    return line;
  };
  const double low = p.power_kw.low, high = p.power_kw.high, median = p.power_kw.median;
  LinePlot plot;
  plot.title = fmt::format("power of {} samples: median and central {:.0f} % band", values.size(),
                           100 * band_coverage);
  plot.x_label = "power, full mill [kW]";
  plot.y_label = "samples";
  plot.series = {histogram, band_lines("median", {median, median}, {0.0, top}, false),
                 band_lines(fmt::format("{:.0f} % band", 100 * band_coverage),
                            {low, low, high, high}, {0.0, top, top, 0.0}, true)};
  write_plot_png(file, plot);
}

void write_sensitivity_plot(const std::filesystem::path& file, const Prediction& p) {
  PlotSeries bars;
  bars.name = "first-order index +- 1 standard error";
  bars.rgb = {0.2, 0.3, 0.7};
  bars.line = false;
  LinePlot plot;
  plot.title = "share of the power's variance due to each input alone";
  plot.x_label = "uncertain input";
  plot.y_label = "first-order sensitivity index";
  for (size_t i = 0; i < p.keys.size(); ++i) {
    bars.x.push_back(static_cast<double>(i + 1));
    bars.y.push_back(p.sensitivity[i].first_order);
    bars.error.push_back(p.sensitivity[i].standard_error);
    plot.x_ticks.emplace_back(static_cast<double>(i + 1), p.keys[i]);
  }
  plot.series.push_back(bars);
  write_plot_png(file, plot);
}

} // namespace

QuantileBand central_band(std::vector<double> values, double coverage) {
  if (values.empty()) throw std::invalid_argument("a band of no values");
  std::sort(values.begin(), values.end());
  return {quantile(values, 0.5), quantile(values, (1.0 - coverage) / 2),
          quantile(values, (1.0 + coverage) / 2)};
}

Prediction summarise_prediction(const PredictionDesign& design, const std::vector<StudyCase>& cases,
                                const std::vector<CaseOutcome>& outcomes) {
  Prediction p;
  p.samples = static_cast<int>(cases.size());
  std::vector<double> bond, arm, noise, gross;
  std::vector<std::vector<double>> coordinates;
  for (size_t c = 0; c < cases.size(); ++c) {
    if (!outcomes[c].ok) {
      ++p.failed;
      continue;
    }
    const EmpiricalPower e = empirical_power(cases[c].scene);
    p.power_kw_per_sample.push_back(outcomes[c].power_kw);
    if (const auto g = gross_power(cases[c].scene, outcomes[c].power_kw)) gross.push_back(g->gross_kw);
    noise.push_back(outcomes[c].power_kw_ci95);
    bond.push_back(e.bond_w / 1000.0);
    arm.push_back(e.torque_arm_w / 1000.0);
    coordinates.push_back(design.coordinates[c]);
  }
  if (p.power_kw_per_sample.empty())
    throw std::runtime_error("every sample blew up numerically: no prediction");
  p.power_kw = central_band(p.power_kw_per_sample);
  p.bond_kw = central_band(bond);
  p.torque_arm_kw = central_band(arm);
  if (!gross.empty()) p.gross_kw = central_band(gross);
  for (const double n : noise) p.mean_run_ci95_kw += n / static_cast<double>(noise.size());
  for (const UncertainInput& input : design.inputs) p.keys.push_back(input.key);
  if (p.power_kw_per_sample.size() >= 8)
    p.sensitivity = first_order_indices(coordinates, p.power_kw_per_sample);
  else
    p.sensitivity.assign(p.keys.size(), {std::nan(""), std::nan("")});
  return p;
}

void write_prediction(const std::filesystem::path& dir, const PredictionDesign& design,
                      const std::vector<StudyCase>& cases, const std::vector<CaseOutcome>& outcomes,
                      const Prediction& p) {
  toml::table sensitivity, errors, inputs;
  for (size_t i = 0; i < p.keys.size(); ++i) {
    if (std::isfinite(p.sensitivity[i].first_order)) {
      sensitivity.insert(p.keys[i], p.sensitivity[i].first_order);
      errors.insert(p.keys[i], p.sensitivity[i].standard_error);
    }
    inputs.insert(p.keys[i], distribution_table(design.inputs[i]));
  }
  toml::table json{
      {"median_kw", p.power_kw.median},
      {"band_kw", band_array(p.power_kw)},
      {"band_coverage", band_coverage},
      {"basis", "net"},
      {"samples", p.samples},
      {"failed_samples", p.failed},
      {"run_noise_ci95_kw", p.mean_run_ci95_kw},
      {"bond_kw", toml::table{{"median", p.bond_kw.median}, {"band", band_array(p.bond_kw)}}},
      {"torque_arm_kw",
       toml::table{{"median", p.torque_arm_kw.median}, {"band", band_array(p.torque_arm_kw)}}},
      {"sensitivity", sensitivity},
      {"sensitivity_standard_error", errors},
      {"sensitivity_estimator", "correlation ratio over sqrt(N) equal-count classes, bias-corrected; "
                                "standard error from 200 bootstrap resamples"},
      {"design", toml::table{{"kind", "latin_hypercube"}, {"seed", design.study.axes.back().values.front()}}},
      {"inputs", inputs}};
  if (p.gross_kw) {
    const GrossPower g = *gross_power(cases.front().scene, p.power_kw.median);
    json.insert("gross", toml::table{{"median_kw", p.gross_kw->median},
                                     {"band_kw", band_array(*p.gross_kw)},
                                     {"no_load", "morrell"},
                                     {"drive_efficiency", g.drive_efficiency},
                                     {"form", "gross = no_load + net / drive_efficiency, per sample"}});
  }
  write_file_atomically(dir / "prediction.json", summary_json(json));

  std::string csv = "sample";
  for (const std::string& key : p.keys) csv.append(",").append(csv_field(key));
  for (const std::string& key : p.keys)
    csv.append(",").append(csv_field(fmt::format("{} (design coordinate)", key)));
  csv += ",run.seed,status,power_kw,power_kw_ci95,bond_kw,torque_arm_kw";
  csv += p.gross_kw ? ",gross_kw,gross_kw_ci95\n" : "\n";
  for (size_t c = 0; c < cases.size(); ++c) {
    csv += std::to_string(cases[c].number);
    for (size_t i = 0; i < p.keys.size(); ++i)
      csv.append(",").append(csv_field(cases[c].axis_values[i]));
    for (size_t i = 0; i < p.keys.size(); ++i)
      csv.append(",").append(exact_number_text(design.coordinates[c][i]));
    const EmpiricalPower e = empirical_power(cases[c].scene);
    const auto number = [&](double x) { return outcomes[c].ok ? exact_number_text(x) : std::string(); };
    csv += fmt::format(",{},{},{},{},{},{}", cases[c].seed, outcomes[c].ok ? "ok" : "unstable",
                       number(outcomes[c].power_kw), number(outcomes[c].power_kw_ci95),
                       exact_number_text(e.bond_w / 1000.0), exact_number_text(e.torque_arm_w / 1000.0));
    if (p.gross_kw) csv += gross_fields(cases[c], outcomes[c]);
    csv += "\n";
  }
  write_file_atomically(dir / "samples.csv", csv);
  write_histogram(dir / "prediction.png", p);
  write_sensitivity_plot(dir / "sensitivity.png", p);
}

std::string prediction_text(const Prediction& p) {
  std::string out = fmt::format(
      "  power (DEM, net)  median {:.4f} kW, {:.0f} % band [{:.4f}, {:.4f}] kW over {} samples{}\n",
      p.power_kw.median, 100 * band_coverage, p.power_kw.low, p.power_kw.high,
      p.power_kw_per_sample.size(),
      p.failed ? fmt::format(" ({} blew up, left out)", p.failed) : std::string());
  if (p.gross_kw)
    out += fmt::format("  power (gross)      median {:.4f} kW, band [{:.4f}, {:.4f}] kW (Morrell's "
                       "no-load + net / drive efficiency)\n",
                       p.gross_kw->median, p.gross_kw->low, p.gross_kw->high);
  out += fmt::format("  run noise          mean 95 % half-width of one sample's run {:.4f} kW\n",
                     p.mean_run_ci95_kw);
  out += fmt::format("  Bond               median {:.4f} kW, band [{:.4f}, {:.4f}] kW\n",
                     p.bond_kw.median, p.bond_kw.low, p.bond_kw.high);
  out += fmt::format("  torque arm         median {:.4f} kW, band [{:.4f}, {:.4f}] kW\n",
                     p.torque_arm_kw.median, p.torque_arm_kw.low, p.torque_arm_kw.high);
  out += "  first-order sensitivity (share of the variance due to each input alone):\n";
  for (size_t i = 0; i < p.keys.size(); ++i)
    out += fmt::format("    {:<28} {:.2f} +- {:.2f}\n", p.keys[i], p.sensitivity[i].first_order,
                       p.sensitivity[i].standard_error);
  return out;
}

} // namespace millsim
