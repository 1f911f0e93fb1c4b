// The 3D part of a contact law's conformance suite (ABI 1.2), appended to law_conformance():
// one line "3D contacts: 2D only" (skipped) for a law without 3D contacts, else
// - 3D history width: canaries around every 3D history row stay untouched (run first; the
//   other 3D checks are skipped when it fails);
// - the 2D numbers in a tilted contact plane: a contact driven through loading, sliding both
//   ways, spin and unloading, its vectors along one in-plane direction t with the spin along
//   n x t, gives the 2D evaluate's F_n, F_t t, torque (n x t) and works (1e-9 of their scale);
// - 3D Coulomb cap |F_t| <= mu max(F_n, 0), F_t in the contact plane, swap symmetry (i and j
//   exchanged: n, the velocities and the spin negated give the same F_n and the opposite F_t
//   and torque, bit for bit, each history double times its entry's parity) and non-negative
//   work over a driven contact with twist;
// - no energy gain in 3D oblique impacts with spin (calibrate/single_contact_3d: pair and wall,
//   the work booked within 1 % of the kinetic energy lost);
// - tangent-vector history stays in the turning contact plane: a ball rolling three times
//   round a fixed sphere.
#pragma once

#include "conformance/check_result.hpp"
#include "plugins/plugin_registry.hpp"

#include <vector>

namespace millsim {

std::vector<CheckResult> law_conformance_3d(const PluginHandle& law);

} // namespace millsim
