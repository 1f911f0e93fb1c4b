// The hysteretic normal force of Walton & Braun, J. Rheol. 30(5) 949-980 (1986): loading
// along the stiffness k1, unloading and reloading along the stiffer k2, with the permanent
// overlap delta_0 (where the unloading line reaches zero force) kept as the contact's history.
//
//   F_n = k2 (delta - delta_0),  delta_0 = max(delta_0, (1 - k1/k2) delta)
//
// The max() puts a contact that reloads past its old unloading line back on the loading line
// F_n = k1 delta. The force is clamped at zero: below delta_0 the bodies are apart in effect.
// A normal impact therefore has the restitution e = sqrt(k1 / k2), the largest overlap
// v sqrt(m_eff / k1) and the contact time (pi / 2) (sqrt(m_eff / k1) + sqrt(m_eff / k2)),
// a quarter period of each spring, for any impact velocity.
//
// The work dissipated is exact: along the loading line from delta_a to delta_b the work put
// in is k1 (delta_b^2 - delta_a^2) / 2, of which the unloading spring stores the fraction
// k1 / k2; the rest, k1 (1 - k1/k2) (delta_b^2 - delta_a^2) / 2, is lost. Nothing is lost on
// the unloading line. The history update does not depend on the time step.
#pragma once

#include <millsim/sdk.hpp>

#include <algorithm>

namespace millsim::walton_braun {

// Writes F_n and its work into `out` (a millsim::sdk::ContactOutput or ContactOutput3d);
// `permanent_overlap` is delta_0 [m], updated.
template <class Output>
void normal_force(double k1, double k2, double overlap, double& permanent_overlap, Output& out) {
  const double plastic = 1.0 - k1 / k2; // fraction of the loading overlap that stays
  const double delta_0 = std::max(permanent_overlap, plastic * overlap);
  if (delta_0 > permanent_overlap) {
    // Loading: from the overlap where the old delta_0 met the loading line to this one.
    const double from = permanent_overlap / plastic;
    out.work_normal_damping = 0.5 * k1 * plastic * (overlap * overlap - from * from);
  }
  permanent_overlap = delta_0;
  out.force_normal = std::max(k2 * (overlap - delta_0), 0.0);
}

} // namespace millsim::walton_braun
