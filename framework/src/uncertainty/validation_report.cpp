#include "uncertainty/validation_report.hpp"

#include "draw/line_plot.hpp"
#include "io/number_text.hpp"
#include "study/results_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace millsim {
namespace {

bool compared(const ValidationRow& row) { return row.measured && row.measured->basis == "net"; }

} // namespace

std::string validation_csv(const std::vector<ValidationRow>& rows) {
  std::string csv = "scene,mill_diameter_m,samples,median_kw,band_low_kw,band_high_kw,"
                    "run_noise_ci95_kw,bond_kw,torque_arm_kw,measured_kw,measured_uncertainty_kw,"
                    "measured_basis,error_kw,relative_error,measured_in_band,wall_s\n";
  for (const ValidationRow& row : rows) {
    const Prediction& p = row.prediction;
    csv += fmt::format("{},{},{},{},{},{},{},{},{}", csv_field(row.scene),
                       exact_number_text(row.mill_diameter_m), p.power_kw_per_sample.size(),
                       exact_number_text(p.power_kw.median), exact_number_text(p.power_kw.low),
                       exact_number_text(p.power_kw.high), exact_number_text(p.mean_run_ci95_kw),
                       exact_number_text(p.bond_kw.median),
                       exact_number_text(p.torque_arm_kw.median));
    if (!row.measured) {
      csv += ",,,,,,";
    } else {
      const MeasuredPower& m = *row.measured;
      csv += fmt::format(",{},{},{}", exact_number_text(m.kw), exact_number_text(m.uncertainty_kw),
                         m.basis);
      if (compared(row)) {
        const double error = p.power_kw.median - m.kw;
        const bool inside = p.power_kw.low <= m.kw && m.kw <= p.power_kw.high;
        csv += fmt::format(",{},{},{}", exact_number_text(error), exact_number_text(error / m.kw),
                           inside ? "yes" : "no");
      } else {
        csv += ",,,gross: not compared";
      }
    }
    csv += fmt::format(",{}\n", exact_number_text(row.wall_s));
  }
  return csv;
}

void write_parity_plot(const std::filesystem::path& file, const std::vector<ValidationRow>& rows) {
  PlotSeries measured, bond, equality;
  measured.name = "DEM against measured (net)";
  measured.rgb = {0.8, 0.1, 0.1};
  measured.line = false;
  bond.name = "DEM against Bond (no net measurement)";
  bond.rgb = {0.2, 0.3, 0.7};
  bond.line = false;
  // Logarithmic: the mills span three decades of power.
  double lo = 1e300, hi = -1e300;
  for (const ValidationRow& row : rows) {
    const Prediction& p = row.prediction;
    PlotSeries& s = compared(row) ? measured : bond;
    s.x.push_back(std::log10(compared(row) ? row.measured->kw : p.bond_kw.median));
    s.y.push_back(std::log10(p.power_kw.median));
    s.error.push_back(std::log10(p.power_kw.high / p.power_kw.low) / 2);
    lo = std::min({lo, s.x.back(), s.y.back()});
    hi = std::max({hi, s.x.back(), s.y.back()});
  }
  equality.name = "equality";
  equality.x = {lo - 0.1, hi + 0.1};
  equality.y = equality.x;
  equality.markers = false;
  equality.dashed = true;
  equality.rgb = {0.4, 0.4, 0.4};
  LinePlot plot;
  plot.title = "validation: DEM median power (bars: half the band's width)";
  plot.x_label = "log10 of the reference power [kW]";
  plot.y_label = "log10 of the DEM power, full mill [kW]";
  plot.series = {equality};
  for (PlotSeries* s : {&measured, &bond})
    if (!s->x.empty()) plot.series.push_back(*s);
  write_plot_png(file, plot);
}

} // namespace millsim
