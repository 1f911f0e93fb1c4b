// Physical constants used in more than one room.
#pragma once

namespace millsim {

// The engine's default gravity, the design impact velocity sqrt(2 g D), the empirical
// formulas and the scene's default settling time all use this value.
inline constexpr double standard_gravity = 9.81; // [m/s^2]

} // namespace millsim
