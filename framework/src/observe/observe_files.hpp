// The observers' result files as CSV text (draw/observer_pictures.hpp draws them).
#pragma once

#include "observe/charge_profile.hpp"
#include "observe/end_wall_wear.hpp"
#include "observe/impact_spectra.hpp"
#include "observe/morrell_angles.hpp"
#include "observe/wear_map.hpp"

#include <string>

namespace millsim::observe {

// Rates are per second of the window, times `scale` (to the whole mill: the slice-to-mill
// mass scale, a slab's mill length over its thickness, 1 for a whole mill), which `scaling`
// states in the header ("slice x 12.5").
std::string spectra_csv(const SpectraResult& r, double scale, const std::string& scaling);
std::string wear_csv(const WearResult& r, double scale, const std::string& scaling,
                     double mill_length);
// A whole mill's: no scaling. By ring of radius, and by sector of angle in the mill frame (a
// second file rather than more columns: sectors and rings are two partitions of the same
// energy, each summing to the end walls' total, with rows of different counts).
std::string end_wall_wear_csv(const EndWallWearResult& r);
std::string end_wall_wear_by_angle_csv(const EndWallWearResult& r);
// `what`: "area" in 2D, "volume" in 3D.
std::string occupancy_csv(const OccupancyGrid& g, const std::string& what);

} // namespace millsim::observe
