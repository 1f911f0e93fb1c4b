// The observers' results as PNG pictures.
#pragma once

#include "observe/charge_profile.hpp"
#include "observe/end_wall_wear.hpp"
#include "observe/impact_spectra.hpp"
#include "observe/morrell_angles.hpp"
#include "observe/wear_map.hpp"

#include <filesystem>

namespace millsim::observe {

// Density (power per decade) and cumulative fraction of the power, by collision energy and by
// impact velocity: impact_energy.png and impact_velocity.png.
void write_spectra_pngs(const SpectraResult& r, double scale, const std::filesystem::path& dir);
// The liner (whole outline, every period showing the averaged map) coloured by wear power
// per unit liner area; corners as dots.
void write_wear_png(const WearResult& r, const WearMap& map, double scale, double mill_length,
                    double shell_radius, const std::filesystem::path& file);
// The same unrolled: normal and shear power per liner area along one period (corners, which
// have no length, are left out; they are in the CSV).
void write_wear_profile_png(const WearResult& r, double scale, double mill_length,
                            const std::filesystem::path& file);
// A whole mill's end walls: normal and shear power per wall area against radius, both walls;
// and against the angle in the mill frame.
void write_end_wall_wear_png(const EndWallWearResult& r, const std::filesystem::path& file);
void write_end_wall_wear_by_angle_png(const EndWallWearResult& r,
                                      const std::filesystem::path& file);
// The occupancy (viridis) with the toe, shoulder, probe circle, centre of gravity and Morrell's
// angles marked.
void write_profile_png(const OccupancyGrid& g, const ChargeShape& shape, const MorrellAngles& m,
                       double shell_radius, const std::filesystem::path& file);

} // namespace millsim::observe
