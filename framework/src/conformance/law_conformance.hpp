// The conformance suite of a contact law plugin: what every law must satisfy, measured the
// same way for any law (`millsim plugin test` and the test suite both run it).
//
// Parameters are the law's declared defaults with `restitution`, `friction` and
// `rolling_friction` set by name where it declares them; a check that needs a parameter the
// law does not declare is skipped with the reason. Checks:
// - prepare accepts the defaults;
// - restitution: head-on impacts, e = 0.1 ... 0.9, ball-ball and ball-liner: the single-
//   contact reference (history-aware, see calibrate/reference_impact.hpp; restitution
//   calibrated first when the law flags it) gives e (within 1e-6 when flagged, 1e-3 e when
//   not), and the engine at t_c / 2000 agrees with the reference within 1 % of e;
// - contact time: the reference's duration of an elastic (or default) impact within 1 % of
//   the law's time_scales();
// - Coulomb cap |F_t| <= mu max(F_n, 0), swap symmetry (i and j exchanged: the same F_n and
//   F_t, opposite rolling torque, each history slot times its declared parity) and
//   non-negative dissipated work, over a made-up history of overlap, sliding and spin;
// - rotation invariance of an oblique, spinning pair impact in the engine;
// - no energy gain (and the ledger balancing the kinetic energy lost within 1 %) over
//   oblique pair impacts and oblique wall impacts with spin;
// - finite outputs, all of them written, at overlaps from 1e-15 m to a whole radius with
//   large rates, sliding and spin;
// - history width: canary values around every history row of a batch stay untouched;
// - then the 3D checks of conformance/law_conformance_3d.hpp ("2D only" for a law without).
#pragma once

#include "conformance/check_result.hpp"
#include "plugins/plugin_registry.hpp"

#include <string>
#include <utility>
#include <vector>

namespace millsim {

// A law's parameters in declared order: its defaults with the named ones replaced.
std::vector<double> law_values(const Plugin& law,
                               const std::vector<std::pair<std::string, double>>& set);

// Whether a law declares a parameter of this name.
bool declares(const Plugin& law, const std::string& name);

std::vector<CheckResult> law_conformance(const PluginHandle& law);

} // namespace millsim
