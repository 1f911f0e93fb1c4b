// The report of `millsim validate`: one row per scene, and a parity plot.
//
// validation.csv columns: scene, mill_diameter_m, samples, median_kw, band_low_kw,
// band_high_kw, run_noise_ci95_kw, bond_kw, torque_arm_kw (medians over the samples),
// measured_kw, measured_uncertainty_kw, measured_basis, error_kw (median - measured),
// relative_error, measured_in_band, wall_s (the scene's runs, summed). The measured columns
// are empty for a scene without [validation]; the comparison columns also for a gross
// measurement, which the DEM's net power is never compared with (measured_in_band then says
// "gross: not compared").
#pragma once

#include "uncertainty/measured_power.hpp"
#include "uncertainty/prediction.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace millsim {

struct ValidationRow {
  std::string scene;
  double mill_diameter_m = 0.0;
  Prediction prediction;
  std::optional<MeasuredPower> measured;
  double wall_s = 0.0;
};

std::string validation_csv(const std::vector<ValidationRow>& rows);

// DEM median (bars: the band) against the measured net power, or against Bond's figure for a
// scene without a net measurement, with the line of equality.
void write_parity_plot(const std::filesystem::path& file, const std::vector<ValidationRow>& rows);

} // namespace millsim
