// Empirical power-draw formulas of ball mills, for comparison with the DEM result.
//
// Units: every function takes SI inputs (m, kg/m^3, rad, rad/s) and returns watts; the
// constants of the published forms, which mix t/m^3 and kW, are converted in the .cpp.
#pragma once

namespace millsim {

// Bond (1961), SI form as given by Rowland and Kjos (1978) and in Datta, Mishra & Rajamani
// (1999): P [kW] = 12.26 rho_b L D^2.3 J (1 - 0.937 J) phi (1 - 0.1 / 2^(9 - 10 phi)),
// rho_b the bulk density of the ball bed [t/m^3], L and D [m] inside the liners, J the
// fractional filling, phi the fraction of critical speed. Second source: Rowland's
// per-tonne form, P/M_b [kW/t] = 4.879 D^0.3 (3.2 - 3 J) phi (1 - 0.1 / 2^(9 - 10 phi)),
// times the ball mass M_b = J (pi/4) D^2 L rho_b gives 4.879 x 3.2 x pi/4 = 12.26 and
// 3 / 3.2 = 0.9375: the same formula. The bulk-density form is equal to the
// solid-density one with 7.33 = 12.26 x (1 - 0.4).
double bond_power_w(double bulk_density, double length, double diameter, double filling,
                    double critical_speed_fraction);

// Half-angle [rad] at the mill axis of the chord that bounds a charge at rest filling the
// fraction `filling` of the cross-section: (theta - sin theta cos theta) / pi = J.
double charge_half_angle(double filling);

// Torque-arm form (Hogg & Fuerstenau 1972): the charge is a rigid circular segment of
// half-angle theta whose chord stands at the dynamic angle of repose alpha; the shell lifts
// its centre of mass, at r_g = (2/3) R sin^3(theta) / (theta - sin theta cos theta) from the
// axis, against gravity: T = M g r_g sin(alpha), P = omega T, which with
// M = rho_b L R^2 (theta - sin theta cos theta) is
// P = (2/3) omega rho_b g L R^3 sin^3(theta) sin(alpha)  [W, SI].
// Second source: with omega = phi 2 pi 42.3 / (60 sqrt D) it becomes the paper's
// P [kW] = 3.627 rho_b [t/m^3] phi L D^2.5 sin^3(theta) sin(alpha) (3.621 with g = 9.81).
double torque_arm_power_w(double bulk_density, double length, double diameter, double filling,
                          double omega, double angle_of_repose);

} // namespace millsim
