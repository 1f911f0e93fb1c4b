// `millsim calibrate closure`: one parameter of the 2D slice fitted so that the slice draws
// the power of the same scenes run in 3D (a slab or the whole mill), and checked on further
// scenes to show how the one value carries (uncertainty/closure_fit.hpp).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace millsim::cli {

struct CalibrateClosureOptions {
  std::vector<std::string> scenes; // fitted
  std::vector<std::string> checks; // run and compared, not fitted
  std::string parameter;           // a real-valued key of the slice
  std::vector<double> bounds;      // LO, HI
  std::string reference_kind;      // slab_3d, mill_3d, slice_2d; empty: slab_3d (2D scenes)
  double slab_thickness = 0.0;     // [m]; 0: four top-ball diameters
  std::vector<std::string> reference_overrides; // the reference only
  std::vector<std::string> overrides;           // both models
  int samples = 8;                              // slice runs per scene
  int jobs = 0;
  uint64_t seed = 1;
  std::string output = "millsim-closure";
};

CLI::App* add_calibrate_closure_command(CLI::App& calibrate, CalibrateClosureOptions& options);

int calibrate_closure_command(const CalibrateClosureOptions& options);

} // namespace millsim::cli
