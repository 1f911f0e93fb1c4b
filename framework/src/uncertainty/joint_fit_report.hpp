// What `millsim calibrate mills` writes: calibration.json, calibrated.toml (the posterior
// means as scene keys, for other scenes' --set or tables) and uncertain.toml (the posterior as
// an [uncertain] table for millsim predict: independent normals, so it drops the correlation,
// which calibration.json keeps).
#pragma once

#include "uncertainty/joint_fit.hpp"
#include "uncertainty/measured_mills.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace millsim {

void write_joint_fit(const std::filesystem::path& dir, const std::vector<FitParameter>& parameters,
                     const std::vector<MeasuredMill>& mills, const JointFit& fit, int samples);

std::string joint_fit_text(const std::vector<FitParameter>& parameters,
                           const std::vector<MeasuredMill>& mills, const JointFit& fit);

// The posterior means as a TOML fragment of scene keys, after the comment line(s) `header`.
std::string calibrated_toml_text(const std::vector<FitParameter>& parameters, const JointFit& fit,
                                 const std::string& header);

} // namespace millsim
