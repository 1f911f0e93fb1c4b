// The observers' result files as CSV text (draw/observer_pictures.hpp draws them).
#pragma once

#include "observe/charge_profile.hpp"
#include "observe/impact_spectra.hpp"
#include "observe/morrell_angles.hpp"
#include "observe/wear_map.hpp"

#include <string>

namespace millsim::observe {

// Rates are per second of the window, times `scale` (the slice-to-mill mass scale).
std::string spectra_csv(const SpectraResult& r, double scale);
std::string wear_csv(const WearResult& r, double scale, double mill_length);
std::string occupancy_csv(const OccupancyGrid& g);

} // namespace millsim::observe
